#pragma once
// The kinds of eye movement a gaze stream is made of (fixations, saccades, smooth pursuit,
// blinks), by name: what the simulated participant does (its truth) and what the event
// classifier (attention/gaze_events.h) finds in the tracked gaze. Names: "fixation",
// "saccade", "pursuit", "blink".

namespace gazelab {

enum class GazeEvent { Fixation = 0, Saccade = 1, Pursuit = 2, Blink = 3 };
const char* gazeEventName(GazeEvent e);

}  // namespace gazelab

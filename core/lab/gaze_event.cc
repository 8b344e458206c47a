#include "lab/gaze_event.h"

namespace gazelab {

const char* gazeEventName(GazeEvent e) {
  switch (e) {
    case GazeEvent::Fixation: return "fixation";
    case GazeEvent::Saccade: return "saccade";
    case GazeEvent::Pursuit: return "pursuit";
    case GazeEvent::Blink: return "blink";
  }
  return "?";
}

}  // namespace gazelab

#include "tracking/gaze_sample.h"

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

const char* gazeSourceName(GazeSource s) {
  switch (s) {
    case GazeSource::None: return "none";
    case GazeSource::Eyes: return "eyes";
    case GazeSource::Head: return "head";
  }
  return "?";
}

}  // namespace gazelab

#include "tracking/gaze_sample.h"

namespace gazelab {

const char* gazeSourceName(GazeSource s) {
  switch (s) {
    case GazeSource::None: return "none";
    case GazeSource::Eyes: return "eyes";
    case GazeSource::Head: return "head";
  }
  return "?";
}

}  // namespace gazelab

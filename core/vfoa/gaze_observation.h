#pragma once
// A gaze tracker's sample as the attention models' observation, in the lab frame (z up): the
// head's forward axis, each named target's direction from between the eyes (in the order of
// `names`; absent where the target is not in `targets`), and the eyes' direction with its
// confidence where the sample's gaze is the eyes'. A sample without a head pose is a gap.
#include <string>
#include <vector>

#include "lab/lab_targets.h"
#include "tracking/gaze_sample.h"
#include "vfoa/vfoa_model.h"

namespace gazelab {

VfoaObservation vfoaObservation(const GazeSample& sample, const std::vector<NamedTarget>& targets, const std::vector<std::string>& names);

}  // namespace gazelab

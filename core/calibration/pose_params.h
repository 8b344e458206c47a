#pragma once
// Poses as Ceres parameter blocks {angle-axis (3), translation (3)}, and the callback that
// relays a solver's iterations to a calibration's progress function.
#include <array>
#include <functional>

#include <ceres/iteration_callback.h>

#include "geometry/pose.h"

namespace gazelab {

std::array<double, 6> poseToParams(const Pose& p);
Pose poseFromParams(const double* q);

// Calls f(iteration, cost) after every iteration; f returning false stops the solve.
class ProgressRelay : public ceres::IterationCallback {
 public:
  explicit ProgressRelay(const std::function<bool(int, double)>& f) : f_(f) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return f_(s.iteration, s.cost) ? ceres::SOLVER_CONTINUE : ceres::SOLVER_ABORT;
  }

 private:
  const std::function<bool(int, double)>& f_;
};

}  // namespace gazelab

#pragma once
// What every calibration solve shares: poses as Ceres parameter blocks {angle-axis (3),
// translation (3)}, the callback that relays a solver's iterations to a calibration's progress
// function, and a solve that turns Ceres' failures into CalibrationErrors.
#include <array>
#include <functional>

#include <string>

#include <ceres/problem.h>
#include <ceres/solver.h>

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

// Solves with the caller's options; `progress` (may be empty) sees every iteration and can
// stop the solve. Throws CalibrationError "<what> stopped before it converged" or
// "<what> failed: <Ceres' message>".
ceres::Solver::Summary solveCalibration(ceres::Problem& problem, ceres::Solver::Options options,
                                        const std::function<bool(int, double)>& progress, const std::string& what);

}  // namespace gazelab

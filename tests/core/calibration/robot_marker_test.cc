#include "calibration/robot_marker.h"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "devices/rgbd_camera.h"
#include "sim/sim_lab_internal.h"
#include "util/random.h"

namespace gazelab {
namespace {

BoardSpec handMarker() {
  BoardSpec b;  // the simulated hand marker: 4x4 squares of 15 mm, 3x3 inner corners
  b.cols = b.rows = 3;
  b.square = 0.015;
  return b;
}

struct Capture {
  std::vector<RobotMarkerSample> samples;
  CameraModel camera;
  Pose camera_from_base_truth;
  Eigen::Vector3d marker_truth;
};

// Baxter's arms set to random joint angles within their limits, kept where the marker is in
// the Kinect's view and faces it (within 55 degrees) and the colour image shows it whole; the
// corners and the joint readings then get the noise of real devices.
Capture capture(std::uint64_t seed, int count) {
  const LabConfig lab = LabConfig::load(defaultLabFilePath());
  SimLab sim(lab, seed);
  sim.setFreeViewing(false);
  Capture out;
  out.camera = sim.kinectTruth().color;  // a calibrated camera (the intrinsics wizard's result)
  const Pose cam = sim.kinectColorPose();
  out.camera_from_base_truth = cam.inverse();
  out.marker_truth = lab.hand_marker_offset;
  const Pose marker_in_hand = poseFromXyzRpy(lab.hand_marker_offset, lab.hand_marker_rpy);
  Random rng(seed * 31 + 7);
  const BoardSpec marker = handMarker();
  for (int attempt = 0; static_cast<int>(out.samples.size()) < count && attempt < 20000; ++attempt) {
    const Arm arm = attempt % 2 ? Arm::Left : Arm::Right;
    const JointLimits& limits = sim.kinematics().limits(arm);
    ArmJoints q;
    for (size_t j = 0; j < q.size(); ++j) q[j] = rng.uniform(limits.lower[j], limits.upper[j]);
    const Pose m = sim.kinematics().forward(arm, q) * marker_in_hand;
    const Eigen::Vector3d in_cam = cam.inverse() * m.translation();
    if (in_cam.z() < 0.35 || in_cam.z() > 0.9 || std::abs(in_cam.x() / in_cam.z()) > 0.5 || std::abs(in_cam.y() / in_cam.z()) > 0.38) continue;
    if (m.linear().col(2).dot((cam.translation() - m.translation()).normalized()) < std::cos(deg2rad(55))) continue;
    sim.robotSim().q[0] = sim.robotSim().q[1] = kBaxterNeutral;
    sim.robotSim().q[static_cast<int>(arm)] = q;
    sim.robotSim().target[0] = sim.robotSim().q[0];
    sim.robotSim().target[1] = sim.robotSim().q[1];
    const RgbdFrame f = *sim.kinect().grab();
    // Search where the marker should be (the wizard predicts it from the poses captured so far).
    const Eigen::Vector2d at = *out.camera.project(in_cam);
    auto corners = detectBoard(f.color, marker, 0, cv::Rect(static_cast<int>(at.x()) - 70, static_cast<int>(at.y()) - 70, 140, 140));
    if (!corners) continue;
    // What the devices report is not exact: 0.2 px on each corner, 0.0003 rad on each joint reading.
    for (auto& c : *corners) c += cv::Point2f(static_cast<float>(rng.normal(0, 0.2)), static_cast<float>(rng.normal(0, 0.2)));
    ArmJoints reported = q;
    for (double& j : reported) j += rng.normal(0, 0.0003);
    out.samples.push_back({sim.kinematics().forward(arm, reported), *corners});
  }
  return out;
}

double angleDeg(const Pose& a, const Pose& b) { return rad2deg(Eigen::AngleAxisd((a * b.inverse()).linear()).angle()); }
double mm(const Pose& a, const Pose& b) { return 1e3 * (a.translation() - b.translation()).norm(); }

Pose fromCv(const cv::Mat& R, const cv::Mat& t) {
  Eigen::Matrix3d r;
  Eigen::Vector3d v;
  cv::cv2eigen(R, r);
  cv::cv2eigen(t, v);
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = v;
  return p;
}

// The camera-to-robot transform within 2 mm and 0.2 degree and the marker's offset within
// 2 mm of the simulator's truth, and no worse than OpenCV's hand-eye solvers on the same samples.
TEST(RobotMarker, RecoversTheKinectToBaxterTransformAndTheMarkerOffset) {
  const Capture c = capture(6, 30);
  ASSERT_GE(c.samples.size(), 20u) << "hand poses with the marker in view";
  const RobotMarkerCalibration r = calibrateRobotMarker(c.camera, handMarker(), c.samples);
  const double ours_deg = angleDeg(r.camera_from_base, c.camera_from_base_truth), ours_mm = mm(r.camera_from_base, c.camera_from_base_truth);
  const double offset_mm = 1e3 * (r.marker_centre_in_hand - c.marker_truth).norm();

  // OpenCV on the same samples, the marker poses with their order resolved as ours.
  std::vector<cv::Mat> R_g2b, t_g2b, R_t2c, t_t2c, R_w2c, t_w2c, R_b2g, t_b2g;
  auto push = [](const Pose& p, std::vector<cv::Mat>& R, std::vector<cv::Mat>& t) {
    cv::Mat r, v;
    cv::eigen2cv(Eigen::Matrix3d(p.linear()), r);
    cv::eigen2cv(Eigen::Vector3d(p.translation()), v);
    R.push_back(r);
    t.push_back(v);
  };
  for (size_t i = 0; i < c.samples.size(); ++i) {
    push(c.samples[i].base_from_hand.inverse(), R_g2b, t_g2b);  // eye-to-hand: base -> gripper in the gripper's place
    push(r.camera_from_marker[i], R_t2c, t_t2c);
    push(r.camera_from_marker[i].inverse(), R_w2c, t_w2c);
    push(c.samples[i].base_from_hand.inverse(), R_b2g, t_b2g);
  }
  cv::Mat R, t;
  cv::calibrateHandEye(R_g2b, t_g2b, R_t2c, t_t2c, R, t, cv::CALIB_HAND_EYE_PARK);
  const Pose park = fromCv(R, t).inverse();  // it returns the camera in the base
  cv::Mat Rb, tb, Rg, tg;
  cv::calibrateRobotWorldHandEye(R_w2c, t_w2c, R_b2g, t_b2g, Rb, tb, Rg, tg, cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH);
  const Pose shah = fromCv(Rb, tb);

  std::printf("robot-marker over %zu poses: rms %.3f px, closed form %.2f mm\n", c.samples.size(), r.rms, 1e3 * r.closed_form_position_rms);
  std::printf("  GazeLab                       %.3f deg %.2f mm (marker offset %.2f mm)\n", ours_deg, ours_mm, offset_mm);
  std::printf("  OpenCV calibrateHandEye PARK  %.3f deg %.2f mm\n", angleDeg(park, c.camera_from_base_truth), mm(park, c.camera_from_base_truth));
  std::printf("  OpenCV RobotWorldHandEye SHAH %.3f deg %.2f mm\n", angleDeg(shah, c.camera_from_base_truth), mm(shah, c.camera_from_base_truth));
  EXPECT_LT(ours_deg, 0.2);
  EXPECT_LT(ours_mm, 2.0);
  EXPECT_LT(offset_mm, 2.0);
  EXPECT_LE(ours_mm, mm(park, c.camera_from_base_truth));
  EXPECT_LE(ours_mm, mm(shah, c.camera_from_base_truth));
  EXPECT_LE(ours_deg, angleDeg(park, c.camera_from_base_truth));
  EXPECT_LE(ours_deg, angleDeg(shah, c.camera_from_base_truth));
}

// Eq. 63's closed form on exact positions returns the transform and offset exactly.
TEST(RobotMarker, ClosedFormOnExactPositions) {
  Random rng(3);
  const Pose truth = poseFromXyzRpy({0.1, -0.2, 0.9}, {0.3, -1.2, 2.0});
  const Eigen::Vector3d t(0.01, -0.02, 0.06);
  std::vector<Pose> hands;
  std::vector<Eigen::Vector3d> X;
  for (int i = 0; i < 10; ++i) {
    hands.push_back(poseFromXyzRpy({rng.uniform(0.5, 0.9), rng.uniform(-0.3, 0.3), rng.uniform(0, 0.4)},
                                   {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)}));
    X.push_back(truth * (hands.back() * t));
  }
  const MarkerPositionFit fit = fitMarkerPositions(hands, X);
  EXPECT_LT((fit.marker_in_hand - t).norm(), 1e-7);
  EXPECT_LT(angleDeg(fit.camera_from_base, truth), 1e-5);
  EXPECT_LT(fit.rms, 1e-7);
}

TEST(RobotMarker, RefusesFewPosesAndAStillWrist) {
  const BoardSpec marker = handMarker();
  RobotMarkerSample s;
  s.corners.resize(9);
  EXPECT_THROW(calibrateRobotMarker(CameraModel(), marker, std::vector<RobotMarkerSample>(5, s)), CalibrationError);
  std::vector<RobotMarkerSample> still(8, s);
  for (size_t i = 0; i < still.size(); ++i) still[i].base_from_hand = poseFromXyzRpy({0.6 + 0.02 * i, 0, 0}, {0, 0, 0.01 * i});
  try {
    calibrateRobotMarker(CameraModel(), marker, still);
    ADD_FAILURE() << "a still wrist was accepted";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("turn the wrist"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gazelab

#include "tracking/eye_model_fit.h"

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "config/lab_config.h"
#include "sim/sim_lab.h"
#include "tracking/face_features.h"
#include "tracking/gaze_tracker.h"
#include "error_slope.h"

namespace gazelab {
namespace {

struct EyeErrors {
  std::vector<double> pan, tilt;  // fitted minus true optical axis, head frame, deg
  std::vector<double> true_pan, true_tilt;
};

// Renders the simulated participant looking at each target and fits the eye model to each eye
// with the true eyeball centre and radius: what is left is the model's and the image's own error.
EyeErrors fitWithTrueEyeballs(std::uint64_t seed, bool true_radius, bool head_camera = false, const EyeModelOptions& options = {},
                              const std::vector<std::string>& targets = {"robot_face", "marker:m1", "marker:m2", "marker:m3", "object:mug",
                                                                         "object:ball", "screen"}) {
  SimLab lab(LabConfig::load(defaultLabFilePath()), seed);
  lab.setFreeViewing(false);
  EyeErrors out;
  for (const std::string& target : targets) {
    lab.setGazeGoal(target);
    lab.step(1.5);
    for (int k = 0; k < 4; ++k) {
      lab.step(0.1);
      const GroundTruth gt = lab.groundTruth();
      if (gt.event != GazeEvent::Fixation || gt.eyelid < 1.0) continue;
      RgbdFrame frame;
      CameraModel model = lab.kinectTruth().color;
      Pose cam_pose = lab.kinectColorPose();
      cv::Rect face_box(gt.face_box);
      if (head_camera) {
        // The active head's left camera, zoomed in on the face and focused on it.
        const Eigen::Vector3d face = lab.participantState().cyclopeanEye(lab.participantTraits());
        lab.aimActiveHead(face, 0.7);
        ImageFrame img;
        lab.renderHeadCamera(0, img);
        frame.color = img.image;
        model = lab.activeHeadCameraModel(0);
        cam_pose = lab.activeHeadCameraPose(0);
        // The face's region from its true pose (the tracker projects the Kinect's estimate).
        Pose head = lab.participantState().headPose();
        head.translation() = face;
        face_box = projectedFaceRegion(model, cam_pose, head);
      } else {
        lab.renderKinect(frame);
      }
      const FaceFeatures f = findFaceFeatures(frame.color, face_box);
      if (!f.found) continue;
      cv::Mat lab8, L;
      cv::cvtColor(frame.color, lab8, cv::COLOR_BGR2Lab);
      cv::extractChannel(lab8, L, 0);
      L.convertTo(L, CV_32F);
      const Pose cam_inv = cam_pose.inverse();
      const ParticipantState& st = lab.participantState();
      const ParticipantTraits& tr = lab.participantTraits();
      const Eigen::Matrix3d head = cam_inv.linear() * st.headPose().linear();
      for (int eye = 0; eye < 2; ++eye) {
        const Eigen::Vector3d c = cam_inv * st.eyeCenter(tr, eye);
        const EyeModelFit fit = fitEyeModel(L, {0, 0}, f.eye[eye].pixels, model, c, true_radius ? tr.eyeball_radius : 0.012, head, options);
        if (!fit.ok) continue;
        const Eigen::Vector2d truth = panTiltFromDirection(head.transpose() * (cam_inv.linear() * st.opticalAxis(tr, eye)));
        out.pan.push_back(rad2deg(fit.angles.x() - truth.x()));
        out.tilt.push_back(rad2deg(fit.angles.y() - truth.y()));
        out.true_pan.push_back(rad2deg(truth.x()));
        out.true_tilt.push_back(rad2deg(truth.y()));
      }
    }
  }
  return out;
}

// On the Kinect's 640x480 image an eye is 10x4 px: the axis is found within a few degrees (the
// iris's centre within about half a pixel), and not moved by the lids, which hide the iris's top
// and bottom (the error does not grow with the true angle by more than a third of it).
TEST(EyeModelFit, RecoversTheOpticalAxisOfSimulatedEyesGivenTheEyeball) {
  for (std::uint64_t seed : {2, 5}) {
    const EyeErrors e = fitWithTrueEyeballs(seed, true);
    ASSERT_GE(e.pan.size(), 20u);
    double sp = 0, st = 0;
    for (size_t i = 0; i < e.pan.size(); ++i) {
      sp += std::abs(e.pan[i]);
      st += std::abs(e.tilt[i]);
    }
    std::printf("seed %d: %zu eyes, mean |error| pan %.2f tilt %.2f deg; error slope against the true angle: pan %.2f, tilt %.2f\n", int(seed),
                e.pan.size(), sp / e.pan.size(), st / e.pan.size(), slope(e.true_pan, e.pan), slope(e.true_tilt, e.tilt));
    EXPECT_LT(sp / e.pan.size(), 4.0);
    EXPECT_LT(st / e.tilt.size(), 6.0);
    EXPECT_LT(std::abs(slope(e.true_pan, e.pan)), 0.35);
    EXPECT_LT(std::abs(slope(e.true_tilt, e.tilt)), 0.4);
  }
}

// In the active head's zoomed camera an eye is 25-30 px wide: the axis within 1-3 degrees, and
// no gain error (the error does not grow with the angle by more than a fifth of it).
TEST(EyeModelFit, RecoversTheOpticalAxisInTheActiveHeadsZoomedImage) {
  for (std::uint64_t seed : {2, 5}) {
    const EyeModelOptions mo = eyeModelOptionsFor(1000);  // as the tracker fits eyes this large
    const EyeErrors e = fitWithTrueEyeballs(seed, true, true, mo);
    ASSERT_GE(e.pan.size(), 20u);
    double sp = 0, st = 0;
    for (size_t i = 0; i < e.pan.size(); ++i) {
      sp += std::abs(e.pan[i]);
      st += std::abs(e.tilt[i]);
    }
    std::printf("head camera, seed %d: %zu eyes, mean |error| pan %.2f tilt %.2f deg; error slope against the true angle: pan %.2f, tilt %.2f\n",
                int(seed), e.pan.size(), sp / e.pan.size(), st / e.pan.size(), slope(e.true_pan, e.pan), slope(e.true_tilt, e.tilt));
    EXPECT_LT(sp / e.pan.size(), 2.0);
    EXPECT_LT(st / e.tilt.size(), 3.5);
    EXPECT_LT(std::abs(slope(e.true_pan, e.pan)), 0.2);
    EXPECT_LT(std::abs(slope(e.true_tilt, e.tilt)), 0.2);
  }
}

// Looking at the robot's face, an iris taller than the opening fills it from lid to lid: only
// its sides show, which hardly say its height. The pupil shows whole, and places it. Over ten
// participants (irises of 5.5-6.5 mm radius) the tilt error is measured with and without it.
TEST(EyeModelFit, ThePupilPlacesTheIrisTheLidsCutAtTopAndBottom) {
  EyeModelOptions iris_only = eyeModelOptionsFor(1000);
  iris_only.pupil = false;
  auto meanAbs = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += std::abs(x);
    return s / v.size();
  };
  double sum_with = 0, sum_without = 0;
  int participants = 0;
  for (std::uint64_t seed : {1, 2, 3, 4, 5, 6, 7, 8, 12, 13}) {
    const EyeErrors with = fitWithTrueEyeballs(seed, true, true, eyeModelOptionsFor(1000), {"robot_face"});
    const EyeErrors without = fitWithTrueEyeballs(seed, true, true, iris_only, {"robot_face"});
    ASSERT_GE(with.tilt.size(), 4u) << "seed " << seed;
    ASSERT_GE(without.tilt.size(), 4u) << "seed " << seed;
    std::printf("seed %d, looking at the robot: mean |tilt error| %.2f deg with the pupil, %.2f with the iris alone (%zu eyes)\n", int(seed),
                meanAbs(with.tilt), meanAbs(without.tilt), with.tilt.size());
    EXPECT_LT(meanAbs(with.tilt), meanAbs(without.tilt) + 1.0) << "seed " << seed;
    sum_with += meanAbs(with.tilt);
    sum_without += meanAbs(without.tilt);
    ++participants;
  }
  std::printf("mean over %d participants: %.2f deg with the pupil, %.2f without\n", participants, sum_with / participants, sum_without / participants);
  EXPECT_LT(sum_with / participants, sum_without / participants - 0.7);
  EXPECT_LT(sum_with / participants, 2.7);
}

}  // namespace
}  // namespace gazelab

#include "tracking/landmark_head_pose.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace gazelab {

const std::vector<FaceModelPoint>& genericFaceModel() {
  // Adult averages: biocular width 90 mm, intercanthal 32 mm, the eyes' corners 12 mm apart front
  // to back, the nose's root 4 mm above them and 10 mm in front of the inner corners, its tip
  // 38 mm below and 26 mm in front, the nostrils 24 mm apart, the mouth 50 mm wide and 76 mm
  // below, the chin 118 mm. The mouth's corners and the chin move with speech and expression.
  static const std::vector<FaceModelPoint> model = {
      {landmark::kRightEyeOuter, {-0.006, -0.045, 0.000}, true}, {landmark::kRightEyeInner, {0.006, -0.016, 0.000}, true},
      {landmark::kLeftEyeInner, {0.006, 0.016, 0.000}, true},    {landmark::kLeftEyeOuter, {-0.006, 0.045, 0.000}, true},
      {landmark::kNasion, {0.016, 0.000, 0.004}, true},          {landmark::kNoseTip, {0.032, 0.000, -0.038}, true},
      {landmark::kNostrilRight, {0.012, -0.012, -0.045}, true},  {landmark::kSubnasale, {0.014, 0.000, -0.048}, true},
      {landmark::kNostrilLeft, {0.012, 0.012, -0.045}, true},    {landmark::kMouthRight, {-0.002, -0.025, -0.076}, false},
      {landmark::kMouthLeft, {-0.002, 0.025, -0.076}, false},    {landmark::kChin, {0.000, 0.000, -0.118}, false},
  };
  return model;
}

CameraModel nominalPhotoCamera(int width, int height) {
  CameraModel c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = width;
  c.cx = 0.5 * (width - 1);
  c.cy = 0.5 * (height - 1);
  return c;
}

LandmarkHeadPose headPoseFromLandmarks(const FaceLandmarks& lm, const CameraModel& camera) {
  // An open mouth drops the chin by centimetres: posed as if it had not, the head would pitch.
  // Open: the inner lips further apart than a tenth of the eyes' span.
  const double span = cv::norm(lm.points[landmark::kLeftEyeOuter] - lm.points[landmark::kRightEyeOuter]);
  const bool mouth_closed = cv::norm(lm.points[landmark::kInnerLipTop] - lm.points[landmark::kInnerLipBottom]) < 0.1 * span;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const FaceModelPoint& p : genericFaceModel()) {
    if (!p.rigid && !mouth_closed) continue;
    object.emplace_back(p.head.x(), p.head.y(), p.head.z());
    image.push_back(lm.points[static_cast<size_t>(p.index)]);
  }
  const cv::Matx33d K(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const cv::Vec<double, 5> dist(camera.k1, camera.k2, camera.p1, camera.p2, camera.k3);
  cv::Mat rvec, tvec;
  LandmarkHeadPose out;
  if (!cv::solvePnP(object, image, K, dist, rvec, tvec, false, cv::SOLVEPNP_SQPNP)) return out;
  cv::solvePnPRefineLM(object, image, K, dist, rvec, tvec);
  if (tvec.at<double>(2) <= 0) return out;
  std::vector<cv::Point2d> back;
  cv::projectPoints(object, rvec, tvec, K, dist, back);
  double sq = 0;
  for (size_t i = 0; i < back.size(); ++i) sq += std::pow(cv::norm(back[i] - image[i]), 2);
  out.rms_px = std::sqrt(sq / static_cast<double>(back.size()));
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d Re;
  cv::cv2eigen(R, Re);
  out.head_to_camera.linear() = Re;
  out.head_to_camera.translation() = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  out.ok = true;
  return out;
}

}  // namespace gazelab

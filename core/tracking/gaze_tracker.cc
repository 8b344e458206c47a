#include "tracking/gaze_tracker.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include "devices/active_head_kinematics.h"
#include "tracking/eye_axes.h"
#include "tracking/eye_model_fit.h"

namespace gazelab {

std::optional<FacePlane> fitFacePlane(std::vector<Eigen::Vector3d> points) {
  // Least squares, twice more without the points beyond 2.5 sigma (hair, background, the nose
  // of a real face), the normal turned towards the camera.
  if (points.size() < 30) return std::nullopt;
  // Points far behind the face's median depth are the wall seen past its edge.
  std::vector<double> zs;
  for (const auto& p : points) zs.push_back(p.z());
  std::nth_element(zs.begin(), zs.begin() + static_cast<long>(zs.size() / 2), zs.end());
  const double z_med = zs[zs.size() / 2];
  points.erase(std::remove_if(points.begin(), points.end(), [&](const Eigen::Vector3d& p) { return std::abs(p.z() - z_med) > 0.1; }), points.end());
  FacePlane plane;
  for (int round = 0; round < 3; ++round) {
    if (points.size() < 30) return std::nullopt;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    plane.normal = eig.eigenvectors().col(0);
    if (plane.normal.dot(-mean) < 0) plane.normal = -plane.normal;
    plane.point = mean;
    double sq = 0;
    for (const auto& p : points) sq += std::pow((p - mean).dot(plane.normal), 2);
    plane.rms = std::sqrt(sq / static_cast<double>(points.size()));
    plane.points = static_cast<int>(points.size());
    const double limit = std::max(2.5 * plane.rms, 0.003);
    points.erase(std::remove_if(points.begin(), points.end(), [&](const Eigen::Vector3d& p) { return std::abs((p - mean).dot(plane.normal)) > limit; }),
                 points.end());
  }
  return plane;
}

std::optional<FacePlane> faceTangentPlane(const std::vector<Eigen::Vector3d>& points, const FacePlane& plane, const Eigen::Vector3d& at) {
  // Heights over the plane as a quadric of the in-plane coordinates (u, v), least squares, twice
  // more without the points beyond 2.5 sigma; its tangent plane at `at`.
  const Eigen::Vector3d n = plane.normal;
  const Eigen::Vector3d u = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  std::vector<Eigen::Vector3d> local;  // u, v, height
  local.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - plane.point;
    if (std::abs(d.dot(n)) < 0.03) local.emplace_back(d.dot(u), d.dot(v), d.dot(n));
  }
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero();
  double rms = 0;
  auto basis = [](const Eigen::Vector3d& l) {
    Eigen::Matrix<double, 6, 1> b;
    b << 1.0, l.x(), l.y(), l.x() * l.x(), l.y() * l.y(), l.x() * l.y();
    return b;
  };
  for (int round = 0; round < 3; ++round) {
    if (local.size() < 60) return std::nullopt;
    Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> Atb = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto& l : local) {
      const auto b = basis(l);
      AtA += b * b.transpose();
      Atb += b * l.z();
    }
    q = AtA.ldlt().solve(Atb);
    double sq = 0;
    for (const auto& l : local) sq += std::pow(l.z() - basis(l).dot(q), 2);
    rms = std::sqrt(sq / static_cast<double>(local.size()));
    const double limit = std::max(2.5 * rms, 0.002);
    local.erase(std::remove_if(local.begin(), local.end(), [&](const Eigen::Vector3d& l) { return std::abs(l.z() - basis(l).dot(q)) > limit; }), local.end());
  }
  const Eigen::Vector3d d = at - plane.point;
  const double a = d.dot(u), b = d.dot(v);
  const double du = q(1) + 2 * q(3) * a + q(5) * b, dv = q(2) + 2 * q(4) * b + q(5) * a;
  FacePlane t;
  t.normal = (n - du * u - dv * v).normalized();
  t.point = plane.point + a * u + b * v + basis({a, b, 0}).dot(q) * n;
  t.rms = rms;
  t.points = static_cast<int>(local.size());
  return t;
}

namespace {

// A head-frame rectangle (x = 0; y from -half_width to half_width, z from top to bottom)
// projected into a camera's image, unclipped; empty when some of it is behind the camera.
cv::Rect projectedHeadRect(const CameraModel& camera, const Pose& camera_to_lab, const Pose& head_lab, double half_width, double top, double bottom) {
  const Pose to_camera = camera_to_lab.inverse() * head_lab;
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (double y : {-half_width, half_width})
    for (double z : {top, bottom}) {
      const auto px = camera.project(to_camera * Eigen::Vector3d(0.0, y, z));
      if (!px) return {};
      u0 = std::min(u0, px->x());
      u1 = std::max(u1, px->x());
      v0 = std::min(v0, px->y());
      v1 = std::max(v1, px->y());
    }
  return cv::Rect(cvRound(u0), cvRound(v0), cvRound(u1 - u0), cvRound(v1 - v0));
}

// The share of skin among the detector's samples in `region` of `bgr`.
double skinShare(const SkinFaceDetector& skin, const cv::Mat& bgr, const cv::Rect& region) {
  const cv::Mat mask = skin.skinMask(bgr);
  const double sx = static_cast<double>(mask.cols) / bgr.cols, sy = static_cast<double>(mask.rows) / bgr.rows;
  const cv::Rect cells = cv::Rect(cvFloor(region.x * sx), cvFloor(region.y * sy), std::max(1, cvRound(region.width * sx)),
                                  std::max(1, cvRound(region.height * sy))) & cv::Rect(0, 0, mask.cols, mask.rows);
  return cells.area() > 0 ? cv::countNonZero(mask(cells)) / static_cast<double>(cells.area()) : 0.0;
}

}  // namespace

cv::Rect projectedFaceRegion(const CameraModel& camera, const Pose& camera_to_lab, const Pose& head_lab) {
  return projectedHeadRect(camera, camera_to_lab, head_lab, 0.085, 0.06, -0.11) & cv::Rect(0, 0, camera.width, camera.height);
}

GazeTracker::GazeTracker(const ChromaChart& chart, const RgbdCalibration& kinect, const Pose& camera_to_lab,
                         const GazeTrackerOptions& options, const ActiveHeadConfig* head)
    : options_(options), skin_chart_(chart, options.skin, options.own_chart), iris_(options.eye_model.iris_radius, options.iris), followed_face_(options.skin.follow_s), depth_(kinect),
      camera_to_lab_(camera_to_lab) {
  if (head) {
    head_config_ = std::make_unique<ActiveHeadConfig>(*head);
    head_calibration_ = ActiveHeadCalibration::nominal(*head);
  }
  if (options.dlib_faces && FaceLandmarkDetector::available()) {
    try {
      dlib_ = std::make_unique<FaceLandmarkDetector>();
    } catch (const std::exception&) {  // no model installed: skin colour alone, as without dlib
    }
  }
}

std::optional<FaceLandmarks> GazeTracker::dlibFace(const cv::Mat& color, const std::optional<SkinFace>& skin, TimestampNs stamp) {
  if (!dlib_) return std::nullopt;
  // A face is searched for at 120 px wide: the detector's window is 80 px, and a face close to it
  // is missed now and then.
  auto near = [&](const cv::Rect& box, double grow) {
    const cv::Rect region(box.x - cvRound(grow * box.width), box.y - cvRound(grow * box.height), cvRound((1 + 2 * grow) * box.width),
                          cvRound((1 + 2 * grow) * box.height));
    return dlib_->detectIn(color, region, std::clamp(120.0 / std::max(box.width, 1), 0.2, 3.0));
  };
  std::vector<FaceLandmarks> found;
  const bool tracking = dlib_stamp_ && stamp >= *dlib_stamp_ && toSeconds(stamp - *dlib_stamp_) <= options_.dlib_hold_s;
  if (tracking) {
    found = near(dlib_box_, 0.5);
  } else if (dlib_frames_since_search_ < 0 || ++dlib_frames_since_search_ >= options_.dlib_search_frames) {
    dlib_frames_since_search_ = 0;
    // In turn: near the skin-colour face, and over the whole image at half size (faces of 160 px
    // and more: a skin-coloured patch elsewhere, hair, may have drawn the skin face away).
    dlib_whole_image_ = !dlib_whole_image_ || !skin;
    found = dlib_whole_image_ ? dlib_->detectIn(color, cv::Rect(0, 0, color.cols, color.rows), 0.5) : near(skin->box, 0.6);
  }
  if (found.empty()) return std::nullopt;
  dlib_box_ = found.front().box;
  dlib_stamp_ = stamp;
  return found.front();
}

GazeTracker::~GazeTracker() = default;

void GazeTracker::setHeadCalibration(const ActiveHeadCalibration& calibration) { head_calibration_ = calibration; }

GazeSample GazeTracker::process(const RgbdFrame& frame, const ActiveHeadFrames* head) {
  GazeSample s;
  s.stamp = frame.stamp;
  if (frame.color.empty() || frame.color.type() != CV_8UC3) {
    s.reason = "no colour image";
    return s;
  }
  // The face being followed keeps its place against larger skin-coloured patches (a poster).
  std::optional<SkinFace> face = skin_chart_.detector(frame.stamp).detect(frame.color, followed_face_.box(frame.stamp));
  const std::optional<FaceLandmarks> landmarks = dlibFace(frame.color, face, frame.stamp);
  if (landmarks) {  // dlib's face stands for the skin patch, and its landmarks give the features
    SkinFace f;
    f.box = landmarks->box;
    f.centre = cv::Point2d(f.box.x + 0.5 * f.box.width, f.box.y + 0.5 * f.box.height);
    f.fill = 1;
    f.followed = true;
    face = f;
    s.landmarks.assign(landmarks->points.begin(), landmarks->points.end());
  }
  if (!face) {
    s.reason = "no face (no face-shaped skin patch)";
    return s;
  }
  s.face = face->box;
  const cv::Rect image(0, 0, frame.color.cols, frame.color.rows);
  if ((face->box & cv::Rect(1, 1, image.width - 2, image.height - 2)) != face->box) {
    s.reason = "the face is cut by the image edge";
    return s;
  }
  const FaceFeatures features = landmarks ? featuresFromLandmarks(frame.color, *landmarks) : findFaceFeatures(frame.color, face->box, options_.features);
  followed_face_.update(*face, features.found, frame.stamp);
  if (features.found) {
    skin_chart_.eyesSeen(frame.color, features, frame.stamp);
    iris_.eyesSeen(frame.stamp);
  }
  // Without the Kinect's eyes (10 px wide, they are lost when the lids lower as the participant
  // looks down) the head pose of a moment ago stands in, if the head's cameras can look for the
  // eyes themselves.
  const bool head_pose_recent = filtered_head_stamp_ > 0 && frame.stamp >= filtered_head_stamp_ &&
                                frame.stamp - filtered_head_stamp_ <= fromSeconds(options_.max_head_pose_age_s);
  // The head's last eyes (its cameras run at half the Kinect's rate), standing for the present;
  // between the head's frames, lids its cameras saw closed are closed still.
  const bool recent = held_.stamp > 0 && frame.stamp - held_.stamp <= fromSeconds(options_.max_hold_s);
  const bool held_closed = !head && recent && held_.closed;
  if (!features.found && !(head && head_pose_recent)) {
    s.reason = held_closed ? "eyes closed (the active head's cameras saw them closed a moment ago)" : features.reason;
    s.lids_closed = features.no_open_eye || held_closed;
    return s;
  }
  Eigen::Vector3d normal_lab;
  std::array<Eigen::Vector3d, 2> eye_surface;
  // A head pose not read from the Kinect's face: the face's normal is its forward axis, and each
  // eye's surface where the Kinect last placed it on the head.
  auto placeByHeadPose = [&] {
    normal_lab = s.head_pose.linear().col(0);
    for (int k = 0; k < 2; ++k) eye_surface[static_cast<size_t>(k)] = s.head_pose * eye_surface_head_[static_cast<size_t>(k)];
  };
  if (features.found) {
    if (!kinectHeadPose(frame, *face, features, s, normal_lab, eye_surface)) return s;
  } else {
    s.head_pose = filtered_head_;
    s.has_head_pose = true;
    placeByHeadPose();
  }

  // The eyes: from the active head's zoomed cameras when they see them (an eye there is 20-30 px
  // wide, against 10 px in the Kinect's image), else from the Kinect.
  std::vector<EyeAxis> axes, lone_eyes;
  bool head_saw_lids = false;  // open or closed
  const double iris_radius = iris_.radius(frame.stamp);
  if (head) {
    std::array<HeadView, 2> views = {headView(*head, 0, s.head_pose, eye_surface), headView(*head, 1, s.head_pose, eye_surface)};
    // The two cameras' features give the head's motion, though not its pose (their nominal
    // kinematics misplace it by centimetres): with the Kinect's eyes each frame ties the two,
    // without them the Kinect's last pose is moved as the stereo pair saw the head move.
    std::optional<StereoHeadPose> stereo;
    if (views[0].features.found && views[1].features.found && views[0].features.eyes == 2 && views[1].features.eyes == 2)
      stereo = stereoHeadPose(views[0].features, views[0].camera, views[0].pose, views[1].features, views[1].camera, views[1].pose);
    if (stereo && features.found) {
      tieStereoToKinect(stereo->head, s.head_pose, frame.stamp);
    } else if (stereo && stereo_tie_.stamp > 0 && frame.stamp - stereo_tie_.stamp <= fromSeconds(options_.max_stereo_tie_age_s) &&
               movedByStereo(stereo->head, s.head_pose)) {
      filterHeadPose(s.head_pose, frame.stamp);
      s.head_from_stereo = true;
      placeByHeadPose();
      views = {headView(*head, 0, s.head_pose, eye_surface), headView(*head, 1, s.head_pose, eye_surface)};
    }
    // The participant's iris is measured where an eye is large enough to show it, and where the
    // Kinect's own head pose places it (the stereo pair's moved one reads it 2% small).
    std::optional<IrisRadiusProbe> probe = s.head_from_stereo ? std::nullopt : iris_.probe(frame.stamp);
    for (int k = 0; k < 2; ++k) {
      const HeadView& v = views[static_cast<size_t>(k)];
      if (!v.image) continue;
      const FaceFeatures& hf = v.features;
      if (!hf.found) {
        // No open eye there: closed lids, if this camera saw the eyes open a moment ago (a
        // camera that has not, for the face's angle to it, is not asked), the eyes are in its
        // image, and they are skin (an arm in front of the face is not).
        const cv::Rect eyes = projectedHeadRect(v.camera, v.pose, s.head_pose, 0.055, 0.02, -0.02);
        const SkinFaceDetector* skin = skin_chart_.followingDetector(frame.stamp);
        const TimestampNs seen_open = head_eyes_seen_stamp_[static_cast<size_t>(k)];
        if (seen_open > 0 && frame.stamp - seen_open <= fromSeconds(options_.max_blink_s) &&
            (eyes & cv::Rect(0, 0, v.image->cols, v.image->rows)) == eyes && eyes.area() > 0 &&
            skinShare(skin ? *skin : skin_chart_.detector(frame.stamp), *v.image, eyes) >= options_.closed_lids_min_skin)
          head_saw_lids = true;
        continue;
      }
      head_saw_lids = true;
      head_eyes_seen_stamp_[static_cast<size_t>(k)] = frame.stamp;
      iris_.eyesSeen(frame.stamp);
      // A lone eye has no partner to check it against: it counts only when no camera sees both.
      std::vector<EyeAxis>& into = hf.eyes == 2 ? axes : lone_eyes;
      for (const EyeAxis& a : eyeAxes(*v.image, hf, v.camera, v.pose, normal_lab, eye_surface, s.head_pose.linear(), iris_radius, probe ? &*probe : nullptr))
        into.push_back(a);
    }
    if (probe) iris_.add(*probe, frame.stamp);
  }
  // Lone eyes stand in when no camera sees both eyes and no pair of a moment ago is held.
  if (axes.empty() && !(recent && !held_.closed)) axes = lone_eyes;
  if (head) s.eyes_camera = axes.empty() ? "" : "head";
  // The zoomed cameras saw the lids and no open eye: they are closed (the Kinect's 10-pixel
  // eyes are not asked), until the head's next frames.
  const bool head_sees_closed = head && head_saw_lids && axes.empty() && lone_eyes.empty();
  if (head_sees_closed) held_ = Held{frame.stamp, {}, true};
  if (head_sees_closed || held_closed) {
    s.tracked_now = features.found || head_sees_closed;
    s.source = GazeSource::Head;
    s.reason = "eyes closed (the active head's cameras see the face but no open eye)";
    s.lids_closed = true;
    s.gaze = {s.head_pose.translation(), s.head_pose.linear().col(0)};
    return s;
  }
  if (axes.empty() && recent && !held_.closed) {
    // The head's cameras run at half the Kinect's rate: between their frames, the last eye
    // directions they gave, held in the head frame, turned with the head pose of now.
    for (EyeAxis a : held_.axes) {
      a.axis = s.head_pose.linear() * a.axis;
      a.centre = s.head_pose * a.centre;
      axes.push_back(a);
    }
    s.eyes_camera = "head";
    s.eyes_held = true;
  }
  if (!s.eyes_held && head && !axes.empty()) {  // this frame's own eyes (held ones must not renew themselves)
    held_.stamp = frame.stamp;
    held_.closed = false;
    held_.axes = axes;
    const Pose to_head = s.head_pose.inverse();
    for (EyeAxis& a : held_.axes) {
      a.axis = to_head.linear() * a.axis;
      a.centre = to_head * a.centre;
    }
  }
  if (axes.empty()) {
    if (!features.found) {
      // Neither the Kinect nor the head's cameras have the eyes: the stand-in head pose is not
      // this frame's own, so the sample has none.
      s.reason = features.reason;
      s.lids_closed = features.no_open_eye;
      s.has_head_pose = false;
      s.head_from_stereo = false;
      return s;
    }
    axes = eyeAxes(frame.color, features, depth_.calibration().color, camera_to_lab_, normal_lab, eye_surface, s.head_pose.linear(), iris_radius);
    s.eyes_camera = "kinect";
  }
  s.tracked_now = features.found || s.head_from_stereo || !s.eyes_held;

  setGazeFromEyes(s, axes, options_.max_eye_disagreement_deg, options_.min_confidence, &eye_surface);
  return s;
}

GazeTracker::HeadView GazeTracker::headView(const ActiveHeadFrames& head, int k, const Pose& head_pose, const std::array<Eigen::Vector3d, 2>& eye_surface) const {
  HeadView v;
  const ImageFrame& img = k == 0 ? head.left : head.right;
  if (img.image.empty() || img.image.type() != CV_8UC3) return v;
  v.camera = head_calibration_.camera(k, head.state.zoom[static_cast<size_t>(k)], head.state.focus[static_cast<size_t>(k)], *head_config_);
  v.pose = head_calibration_.cameraPose(*head_config_, head.state.position, k);
  // Where the face is in this camera: the head pose projected.
  const cv::Rect hbox = projectedFaceRegion(v.camera, v.pose, head_pose) & cv::Rect(0, 0, img.image.cols, img.image.rows);
  if (hbox.width < 40 || hbox.height < 40) return v;  // behind the camera, or mostly outside the image
  v.image = &img.image;
  // Where the eyes are, by the head pose: an eye alone there is taken when the other is
  // hidden (the face turned from this camera, an arm before it).
  ExpectedEyes expected;
  expected.tolerance_px = options_.lone_eye_tolerance * hbox.width;
  bool expect = true;
  for (int e = 0; e < 2; ++e) {
    const auto px = v.camera.project(v.pose.inverse() * eye_surface[static_cast<size_t>(e)]);
    if (px) expected.at[e] = cv::Point2d(px->x(), px->y());
    expect = expect && px.has_value();
  }
  v.features = findFaceFeatures(img.image, hbox, options_.features, expect ? &expected : nullptr);
  return v;
}

void GazeTracker::tieStereoToKinect(const Pose& stereo, const Pose& kinect, TimestampNs stamp) {
  // Averaged over the last frames (each new tie weighs a quarter), so that one frame's feature
  // noise is not carried through a whole stretch without the Kinect's eyes.
  const Eigen::Quaterniond rotation(stereo.linear().transpose() * kinect.linear());
  const Eigen::Vector3d offset = stereo.inverse() * kinect.translation();
  if (stereo_tie_.stamp > 0 && stamp > stereo_tie_.stamp && stamp - stereo_tie_.stamp <= fromSeconds(0.2)) {
    stereo_tie_.rotation = stereo_tie_.rotation.slerp(0.25, rotation);
    stereo_tie_.offset += 0.25 * (offset - stereo_tie_.offset);
  } else {
    stereo_tie_.rotation = rotation;
    stereo_tie_.offset = offset;
  }
  stereo_tie_.stamp = stamp;
}

bool GazeTracker::movedByStereo(const Pose& stereo, Pose& head_pose) const {
  Pose moved = Pose::Identity();
  moved.linear() = (Eigen::Quaterniond(stereo.linear()) * stereo_tie_.rotation).toRotationMatrix();
  moved.translation() = stereo * stereo_tie_.offset;
  // A head turns a few degrees between the head's frames: a larger step is a wrong feature.
  if (Eigen::Quaterniond(moved.linear()).angularDistance(Eigen::Quaterniond(head_pose.linear())) > deg2rad(options_.max_stereo_step_deg)) return false;
  head_pose = moved;
  return true;
}

void GazeTracker::filterHeadPose(Pose& pose, TimestampNs stamp) {
  // The head turns smoothly: between frames a small change of the estimate is mostly the depth's
  // and the features' noise, a large one the head moving. Each frame moves the estimate a share
  // of the way from the last, the larger the change the larger the share (all of it from the
  // filter's limit on); rotation and position each so.
  if (filtered_head_stamp_ > 0 && stamp > filtered_head_stamp_ && stamp - filtered_head_stamp_ <= fromSeconds(0.1)) {
    auto share = [](double change, double limit) { return limit > 0 ? std::clamp(change / limit, 0.3, 1.0) : 1.0; };
    const Eigen::Quaterniond last(filtered_head_.linear()), now(pose.linear());
    pose.linear() = last.slerp(share(last.angularDistance(now), deg2rad(options_.head_filter_deg)), now).toRotationMatrix();
    const Eigen::Vector3d moved = pose.translation() - filtered_head_.translation();
    pose.translation() = filtered_head_.translation() + share(moved.norm(), options_.head_filter_m) * moved;
  }
  filtered_head_ = pose;
  filtered_head_stamp_ = stamp;
}

bool GazeTracker::kinectHeadPose(const RgbdFrame& frame, const SkinFace& face, const FaceFeatures& features, GazeSample& s, Eigen::Vector3d& normal_lab,
                                 std::array<Eigen::Vector3d, 2>& eye_surface) {
  for (int k = 0; k < 2; ++k) s.iris[k] = features.eye[k].iris;
  if (features.has_mouth) s.mouth = features.mouth;
  // The head pose from the face's surface: a plane fitted to the registered depth between the
  // brows and the mouth (its normal is the face's forward axis; thousands of points average the
  // Kinect's noise, which two or three landmark depths would not), and the line between the eyes.
  const EyeFeature &r_eye = features.eye[0], &l_eye = features.eye[1];
  const double span = l_eye.opening.x - r_eye.opening.x;
  const double eye_y = 0.5 * (r_eye.opening.y + l_eye.opening.y);
  const double bottom = features.has_mouth ? features.mouth.y + 0.15 * span : eye_y + 1.4 * span;
  const cv::Rect surface(cvRound(r_eye.opening.x - 0.35 * span), cvRound(eye_y - 0.25 * span), cvRound(1.7 * span), cvRound(bottom - eye_y + 0.25 * span));
  // Depth is needed on that surface and on the eyes only, of the face (nothing nearer than a face
  // of its box's width can be).
  const cv::Rect eyes_region = cv::Rect(r_eye.box.tl() - cv::Point(1, 1), r_eye.box.br() + cv::Point(1, 1)) |
                               cv::Rect(l_eye.box.tl() - cv::Point(1, 1), l_eye.box.br() + cv::Point(1, 1));
  depth_.update(frame.disparity, surface | eyes_region, depth_.nearestFace(face.box.width));
  const std::vector<Eigen::Vector3d> points = depth_.pointsIn(surface);
  std::optional<FacePlane> plane = fitFacePlane(points);
  if (!plane) {
    s.reason = "no depth on the face";
    return false;
  }
  const CameraModel& cam = depth_.calibration().color;
  auto onPlane = [&](const cv::Point2d& px) {
    const Ray ray{Eigen::Vector3d::Zero(), cam.pixelRay({px.x, px.y})};
    return Eigen::Vector3d(ray.direction * intersectPlane(ray, plane->normal, plane->normal.dot(plane->point)));
  };
  // The face curves: the plane's normal is the mean of the region's normals, which turns with
  // where the region falls on the face (towards the camera by about a fifth of the angle between
  // them). Between the eyes, on the face's symmetry plane, the surface's own normal turns with
  // the head alone: the head's heading is that normal's, about the head's up axis; its pitch
  // stays the plane's (the surface at the eyes' level leans up, by each face's own shape).
  {
    const Eigen::Vector3d a0 = onPlane(r_eye.opening), a1 = onPlane(l_eye.opening);
    if (const auto tangent = faceTangentPlane(points, *plane, 0.5 * (a0 + a1))) {
      const Eigen::Vector3d up = plane->normal.cross((a1 - a0).normalized()).normalized();
      plane->normal = (tangent->normal - tangent->normal.dot(up) * up).normalized();
    }
  }
  const Eigen::Vector3d e0 = onPlane(r_eye.opening), e1 = onPlane(l_eye.opening);
  const Eigen::Vector3d x = plane->normal;
  Eigen::Vector3d y = e1 - e0;
  y = (y - y.dot(x) * x).normalized();
  const Eigen::Vector3d z = x.cross(y);
  Pose head_cam = Pose::Identity();
  head_cam.linear() << x, y, z;
  head_cam.translation() = 0.5 * (e0 + e1);
  s.head_pose = camera_to_lab_ * head_cam;
  filterHeadPose(s.head_pose, frame.stamp);
  s.has_head_pose = true;

  // The face's normal in the lab: what every camera's eye fit starts from.
  normal_lab = camera_to_lab_.linear() * plane->normal;
  // Each eye's own surface: the plane through the face's middle lies millimetres in front of the
  // eyes (the face curves back towards its sides), which would put the eyeballs' centres too far
  // forward; the median depth of the eye's own pixels, along the normal, places each eye's plane,
  // and the eye's point on it is where the opening's centre meets it.
  const Pose lab_to_head = s.head_pose.inverse();
  for (int k = 0; k < 2; ++k) {
    const cv::Rect& b = features.eye[k].box;
    std::vector<double> along;
    for (const Eigen::Vector3d& p : depth_.pointsIn(cv::Rect(b.x - 1, b.y - 1, b.width + 2, b.height + 2)))
      along.push_back(plane->normal.dot(p - plane->point));
    double offset = 0;
    if (along.size() >= 5) {
      std::nth_element(along.begin(), along.begin() + static_cast<long>(along.size() / 2), along.end());
      offset = std::clamp(along[along.size() / 2], -0.015, 0.015);
    }
    eye_surface[static_cast<size_t>(k)] = camera_to_lab_ * ((k == 0 ? e0 : e1) + offset * plane->normal);
    eye_surface_head_[static_cast<size_t>(k)] = lab_to_head * eye_surface[static_cast<size_t>(k)];
  }
  return true;
}

std::vector<EyeAxis> GazeTracker::eyeAxes(const cv::Mat& image, const FaceFeatures& f, const CameraModel& camera, const Pose& camera_to_lab,
                                          const Eigen::Vector3d& normal_lab, const std::array<Eigen::Vector3d, 2>& eye_surface_lab,
                                          const Eigen::Matrix3d& head_lab, double iris_radius, IrisRadiusProbe* probe) const {
  const Pose lab_to_camera = camera_to_lab.inverse();
  const Eigen::Vector3d n = lab_to_camera.linear() * normal_lab;
  const Eigen::Matrix3d head = lab_to_camera.linear() * head_lab;
  std::array<std::optional<Eigen::Vector3d>, 2> centres;
  for (int k = 0; k < 2; ++k) {
    const EyeFeature& e = f.eye[k];
    if (e.pixels.empty()) continue;  // this eye was not seen
    // The eyeball's centre: behind the middle of the eye's two corners, which sit level with it
    // either side (the opening's centroid is not: the lids are not symmetric about the eye, and a
    // view from the side foreshortens one half), the corners seen on the eye's plane.
    //
    // The corners lie behind that plane (corners_behind on average). Seen from the side, a corner
    // put on the plane slides across the face by its depth times the tangent of the view angle,
    // and the eyeball's centre with it, so that the eye's angle gained a part of the head's angle
    // to the camera (the head cameras see the face from 20-30 deg aside: a pan gain of 1.2-1.35).
    // Seen from below it slides down the face likewise, and the tilt gained. Both are undone by
    // placing the corners at their depth (the height at corners_behind_for_height).
    const Eigen::Vector3d q = lab_to_camera * eye_surface_lab[static_cast<size_t>(k)];
    const Eigen::Vector3d across = head.col(1), up = head.col(2);
    // From the nose's side and far off the face's axis, the outer corner is at the silhouette.
    const Eigen::Vector3d to_camera = head.transpose() * (-q).normalized();
    const bool from_nose_side = (k == 0 ? -1.0 : 1.0) * to_camera.y() < 0;
    if (from_nose_side && std::acos(std::clamp(to_camera.x(), -1.0, 1.0)) > deg2rad(options_.max_nasal_view_deg)) continue;
    const double plane = n.dot(q);
    Eigen::Vector3d mid = Eigen::Vector3d::Zero(), slide = Eigen::Vector3d::Zero();
    bool seen = true;
    for (int c = 0; c < 2; ++c) {
      const Ray ray{Eigen::Vector3d::Zero(), camera.pixelRay({e.corners[c].x, e.corners[c].y})};
      const double t = intersectPlane(ray, n, plane);
      if (t <= 0) seen = false;
      mid += 0.5 * t * ray.direction;
      const Eigen::Vector3d aside = (intersectPlane(ray, n, plane - options_.eyeball.corners_behind) - t) * ray.direction;
      const Eigen::Vector3d below = (intersectPlane(ray, n, plane - options_.eyeball.corners_behind_for_height) - t) * ray.direction;
      slide += 0.5 * (across * across.dot(aside) + up * up.dot(below));
    }
    if (seen) centres[static_cast<size_t>(k)] = mid + slide - head.col(0) * options_.eyeball.centre_behind;
  }
  EyeModelOptions eye_model = options_.eye_model;
  eye_model.iris_radius = iris_radius;
  std::vector<EyeAxis> out = fitEyeAxes(image, f, camera, centres, options_.eyeball.radius, head, eye_model, probe);
  for (EyeAxis& a : out) {
    a.axis = camera_to_lab.linear() * a.axis;
    a.centre = camera_to_lab * a.centre;
  }
  return out;
}

}  // namespace gazelab

#include "experiment/calibration_capture.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "calibration/board.h"
#include "calibration/calibration_file.h"
#include "calibration/capture_folder.h"
#include "calibration/focus_table.h"
#include "calibration/robot_marker_poses.h"
#include "devices/rgbd_camera.h"
#include "recording/image_file.h"
#include "sim/board_holder.h"
#include "sim/sim_lab_internal.h"

namespace gazelab {

namespace fs = std::filesystem;

CaptureKind parseCaptureKind(const std::string& w) {
  if (w == "camera") return CaptureKind::Camera;
  if (w == "stereo") return CaptureKind::Stereo;
  if (w == "rgbd") return CaptureKind::Rgbd;
  if (w == "zoom") return CaptureKind::Zoom;
  if (w == "robot-marker") return CaptureKind::RobotMarker;
  throw std::invalid_argument("'" + w + "' is not a capture kind (camera, stereo, rgbd, zoom, robot-marker)");
}

namespace {

std::string viewName(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "view_%03d", i);
  return buf;
}

void makeDir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec) throw std::runtime_error(p.string() + ": cannot be created: " + ec.message());
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
  if (!out) throw std::runtime_error(p.string() + ": cannot be written");
}

void writePoseTruth(cv::FileStorage& fs, const std::string& name, const Pose& p) {
  cv::Mat m(4, 4, CV_64F);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m.at<double>(i, j) = p.matrix()(i, j);
  fs << name << m;
}

// The board every capture but the robot's uses: 9x6 inner corners of 40 mm.
BoardSpec captureBoard(double square) {
  BoardSpec b;
  b.square = square;
  return b;
}

BoardHolderOptions holderFor(const BoardSpec& b) {
  BoardHolderOptions o;
  o.board.cols = b.cols + 1;
  o.board.rows = b.rows + 1;
  o.board.square = b.square;
  return o;
}

// Writes the image and keeps it only if the board is found in it as the folder's reader will
// find it (decoded to grey from the file); the view the operator captured must be one the
// calibration can use.
bool writeIfBoardFound(const fs::path& path, const cv::Mat& image, const BoardSpec& board) {
  writeImageFile(path.string(), image);
  if (detectBoard(readImageFile(path.string(), cv::IMREAD_GRAYSCALE), board)) return true;
  fs::remove(path);
  return false;
}

class Capture {
 public:
  Capture(const LabConfig& lab, const SimCaptureOptions& o) : lab_(lab), o_(o), sim_(lab, o.seed) {
    sim_.setFreeViewing(false);
    root_ = o.out_dir;
    if (fs::exists(root_ / "truth.yaml")) throw std::runtime_error(root_.string() + ": holds a capture already");
    makeDir(root_);
  }

  SimCaptureSummary run() {
    switch (o_.kind) {
      case CaptureKind::Camera: kinect(false); break;
      case CaptureKind::Rgbd: kinect(true); break;
      case CaptureKind::Stereo: stereo(); break;
      case CaptureKind::Zoom: zoom(); break;
      case CaptureKind::RobotMarker: robotMarker(); break;
    }
    return summary_;
  }

 private:
  void progress(double f) const {
    if (o_.progress) o_.progress(f);
  }

  void kinect(bool rgbd) {
    const BoardSpec board = captureBoard(0.04);
    summary_.board = "9x6 0.04";
    const fs::path color = rgbd ? root_ / "color" : root_;
    makeDir(color);
    if (rgbd) {
      makeDir(root_ / "disparity");
      makeDir(root_ / "ir");
    }
    BoardHolder holder(holderFor(board), o_.seed);
    const Pose cam = sim_.kinectColorPose();
    for (int k = 0; summary_.views < o_.views && k < 8 * o_.views; ++k, ++summary_.attempts) {
      sim_.setBoard(holder.placement(cam, k * (holder.options().hold_s + holder.options().move_s)));
      const RgbdFrame f = *sim_.kinect().grab();
      if (!detectBoard(f.color, board)) continue;
      const std::string name = viewName(summary_.views);
      if (!writeIfBoardFound(color / (name + ".png"), f.color, board)) continue;
      ++summary_.views;
      if (rgbd) {
        writeImageFile((root_ / "disparity" / (name + ".png")).string(), f.disparity);
        writeImageFile((root_ / "ir" / (name + ".png")).string(), sim_.renderKinectIr());
      }
      progress(static_cast<double>(summary_.views) / o_.views);
    }
    const KinectTruth& t = sim_.kinectTruth();
    writeCalibrationYaml((root_ / "truth.yaml").string(), [&](cv::FileStorage& fs) {
      fs << "source" << "simulated lab, ground truth: for evaluation only";
      writeCameraFields(fs, "", t.color);
      writeCameraFields(fs, "depth_", t.depth);
      writePoseTruth(fs, "depth_to_color", t.depth_to_color);
      fs << "disparity_c0" << t.disparity.c0 << "disparity_c1" << t.disparity.c1;
    });
  }

  void stereo() {
    const BoardSpec board = captureBoard(0.04);
    summary_.board = "9x6 0.04";
    makeDir(root_ / "left");
    makeDir(root_ / "right");
    const double vergence = -0.12;  // converging on the board's span, 1.2 m ahead
    sim_.headSim().q = {0, 0, vergence, -vergence};
    summary_.vergence = std::array<double, 2>{vergence, -vergence};
    sim_.headSim().zoom = {0.1, 0.1};  // wide: the board clears the table's objects
    const double focus = lab_.active_head.focusFor(0.1, 1.2);  // focused on the boards' span
    sim_.headSim().focus = {focus, focus};
    BoardHolderOptions h = holderFor(board);
    h.near = 0.7;
    h.far = 2.0;
    h.spread_x = 0.12;
    h.spread_y = 0.08;
    h.offset_y = -0.16;  // above the table
    h.max_tilt_deg = 35;
    BoardHolder holder(h, o_.seed);
    // The assistant faces the pair: the frame between the cameras looking along the head's zero.
    const ActiveHeadConfig& hc = lab_.active_head;
    const Pose ahead = poseFromXyzRpy(hc.position, {0, 0, hc.yaw}) * bodyFromOptical();
    for (int k = 0; summary_.views < o_.views && k < 12 * o_.views; ++k, ++summary_.attempts) {
      BoardPlacement b = holder.options().board;
      b.pose = ahead * holder.place(k);
      sim_.setBoard(b);
      ImageFrame l, r;
      sim_.renderHeadCamera(0, l);
      sim_.renderHeadCamera(1, r);
      if (!detectBoard(l.image, board) || !detectBoard(r.image, board)) continue;
      const std::string name = viewName(summary_.views) + ".png";
      if (!writeIfBoardFound(root_ / "left" / name, l.image, board)) continue;
      if (!writeIfBoardFound(root_ / "right" / name, r.image, board)) {
        fs::remove(root_ / "left" / name);
        continue;
      }
      ++summary_.views;
      progress(static_cast<double>(summary_.views) / o_.views);
    }
    writeCalibrationYaml((root_ / "truth.yaml").string(), [&](cv::FileStorage& fs) {
      fs << "source" << "simulated lab, ground truth: for evaluation only";
      writeCameraFields(fs, "left_", sim_.activeHeadCameraModel(0));
      writeCameraFields(fs, "right_", sim_.activeHeadCameraModel(1));
      writePoseTruth(fs, "right_from_left", sim_.activeHeadCameraPose(1).inverse() * sim_.activeHeadCameraPose(0));
    });
  }

  // Willson's procedure: the focus per zoom for one object distance, from a focus sweep at each
  // zoom with the board held square-on at that distance; the table's line then sets the focus
  // of each zoom's calibration views.
  FocusSweep sweepFocus(double zoom, const BoardSpec& board) {
    sim_.headSim().zoom = {zoom, zoom};
    const double distance = o_.focus_distance;
    BoardPlacement b = holderFor(board).board;
    b.pose = sim_.activeHeadCameraPose(0) * poseFromXyzRpy({0, 0, distance}, {0, 0, 0}) * poseFromXyzRpy({0, 0, 0}, {kPi, 0, 0});
    sim_.setBoard(b);
    // The sharpness is measured over the board, where it is found at the nominal focus.
    const double nominal = lab_.active_head.focusFor(zoom, distance);
    sim_.headSim().focus = {nominal, nominal};
    ImageFrame f;
    sim_.renderHeadCamera(0, f);
    const auto corners = detectBoard(f.image, board);
    const cv::Rect region = sweepRegion(f.image.size(), corners ? &*corners : nullptr);
    FocusSweep sweep;
    sweep.zoom = zoom;
    for (const double focus : focusSweepSettings()) {
      sim_.headSim().focus = {focus, focus};
      sim_.renderHeadCamera(0, f);
      sweep.focus.push_back(focus);
      sweep.sharpness.push_back(imageSharpness(f.image, region));
    }
    return sweep;
  }

  void zoom() {
    const BoardSpec board = captureBoard(0.02);
    summary_.board = "9x6 0.02";
    const int n = std::max(2, o_.zoom_settings);
    sim_.headSim().q = {1.45, 0.0, 0.0, 0.0};  // turned to its left, where the lab is open
    std::vector<FocusSweep> sweeps;
    std::string sweep_rows = "distance,zoom,focus,sharpness\n";
    for (int s = 0; s < n; ++s) {
      sweeps.push_back(sweepFocus(s / (n - 1.0), board));
      for (size_t k = 0; k < sweeps.back().focus.size(); ++k) {
        char row[128];
        std::snprintf(row, sizeof row, "%.4f,%.6f,%.4f,%.3f\n", o_.focus_distance, sweeps.back().zoom, sweeps.back().focus[k], sweeps.back().sharpness[k]);
        sweep_rows += row;
      }
    }
    const FocusTable table = fitFocusTable(o_.focus_distance, sweeps);  // before anything is written
    writeText(root_ / "focus_sweeps.csv", sweep_rows);
    std::string settings = "zoom,focus,folder\n";
    for (int s = 0; s < n; ++s) {
      const double zoom = s / (n - 1.0), focus = table.focusAt(zoom);
      sim_.headSim().zoom = {zoom, zoom};
      sim_.headSim().focus = {focus, focus};
      BoardHolder holder(zoomViewHolder(lab_.active_head, zoom, focus), o_.seed * 100 + static_cast<std::uint64_t>(s));
      const std::string folder = "zoom_" + std::to_string(s);
      makeDir(root_ / folder);
      const Pose cam = sim_.activeHeadCameraPose(0);
      int kept = 0;
      for (int k = 0; kept < o_.views && k < 6 * o_.views; ++k, ++summary_.attempts) {
        BoardPlacement b = holder.options().board;
        b.pose = cam * holder.place(k);
        sim_.setBoard(b);
        ImageFrame f;
        sim_.renderHeadCamera(0, f);
        if (!detectBoard(f.image, board) || !writeIfBoardFound(root_ / folder / (viewName(kept) + ".png"), f.image, board)) continue;
        ++kept;
        ++summary_.views;
      }
      char row[128];
      std::snprintf(row, sizeof row, "%.6f,%.6f,%s\n", zoom, focus, folder.c_str());
      settings += row;
      progress((s + 1.0) / n);
    }
    writeText(root_ / "settings.csv", settings);
    const ZoomLens& t = sim_.activeHeadTruth().lens[0];
    writeCalibrationYaml((root_ / "truth.yaml").string(), [&](cv::FileStorage& fs) {
      fs << "source" << "simulated lab, ground truth (left camera's lens): for evaluation only";
      fs << "fx" << cv::Mat(std::vector<double>(t.fx.k.data(), t.fx.k.data() + 6), true);
      fs << "ox" << cv::Mat(std::vector<double>(t.ox.k.data(), t.ox.k.data() + 6), true);
      fs << "oy" << cv::Mat(std::vector<double>(t.oy.k.data(), t.oy.k.data() + 6), true);
    });
  }

  void robotMarker() {
    BoardSpec marker;  // the hand marker: 4x4 squares of 15 mm, 3x3 inner corners
    marker.cols = marker.rows = 3;
    marker.square = 0.015;
    summary_.board = "3x3 0.015";
    // Planned from what the operator knows: the lab file's nominal Kinect placement and marker mount.
    const CameraModel nominal = lab_.kinect.color;
    const Pose camera_nominal = cameraLookAt(lab_.kinect.position, lab_.kinect.look_at);
    const Pose mount = poseFromXyzRpy(lab_.hand_marker_offset, lab_.hand_marker_rpy);
    MarkerPosePlanOptions plan;
    plan.count = 3 * o_.views;  // some will be hidden by the arm or out of focus
    plan.seed = o_.seed;
    const auto poses = planMarkerPoses(sim_.kinematics(), nominal, camera_nominal, mount, plan);
    std::string csv = robotMarkerPosesHeader() + "\n";
    Robot& robot = sim_.robot();
    for (const MarkerHandPose& p : poses) {
      if (summary_.views >= o_.views) break;
      ++summary_.attempts;
      const Arm other = p.arm == Arm::Left ? Arm::Right : Arm::Left;
      robot.moveArm(other, kBaxterNeutral, 1.0);
      robot.moveArm(p.arm, p.joints, 1.0);
      for (int t = 0; t < 100 && (t < 2 || robot.state().moving); ++t) sim_.step(0.1);
      const RgbdFrame f = *sim_.kinect().grab();
      if (!detectBoard(f.color, marker, 0, markerSearchRegion(p.predicted, f.color.size()))) continue;
      const std::string name = viewName(summary_.views++) + ".png";
      writeImageFile((root_ / name).string(), f.color);
      csv += robotMarkerPoseRow(name, robot.endpointPose(p.arm)) + "\n";
      progress(static_cast<double>(summary_.views) / o_.views);
    }
    writeText(root_ / "poses.csv", csv);
    const Pose cam = sim_.kinectColorPose();
    writeCalibrationYaml((root_ / "truth.yaml").string(), [&](cv::FileStorage& fs) {
      fs << "source" << "simulated lab, ground truth: for evaluation only";
      writeCameraFields(fs, "", sim_.kinectTruth().color);
      writePoseTruth(fs, "camera_from_base", cam.inverse());
      writePoseTruth(fs, "hand_from_marker", mount);
    });
  }

  const LabConfig& lab_;
  SimCaptureOptions o_;
  SimLab sim_;
  fs::path root_;
  SimCaptureSummary summary_;
};

}  // namespace

SimCaptureSummary captureSimulated(const LabConfig& lab, const SimCaptureOptions& options) {
  if (options.views < 1) throw std::invalid_argument("a capture needs at least one view");
  return Capture(lab, options).run();
}

}  // namespace gazelab

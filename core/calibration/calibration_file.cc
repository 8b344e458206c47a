#include "calibration/calibration_file.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>

#include <cmath>

#include <opencv2/core.hpp>

#include "calibration/camera_calibration.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/robot_marker.h"
#include "calibration/stereo_calibration.h"
#include "calibration/zoom_lens_fit.h"
#include "config/key_value_file.h"

namespace gazelab {

namespace {

cv::Mat cameraMatrix(const CameraModel& c) { return (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1); }

// Moves a finished temporary file into place; on failure removes it and says why.
void commit(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw FileError({{path, 0, "", "cannot be written: " + ec.message()}});
  }
}

std::string nowText() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buf;
}

}  // namespace

void writeCalibrationYaml(const std::string& path, const std::function<void(cv::FileStorage&)>& write) {
  const std::string tmp = path + ".part";
  try {
    cv::FileStorage fs;
    fs.open(tmp, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw FileError({{path, 0, "", "cannot be written"}});
    fs << "calibration_time" << nowText();
    write(fs);
    fs.release();
  } catch (const cv::Exception& e) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw FileError({{path, 0, "", std::string("cannot be written: ") + e.what()}});
  }
  commit(tmp, path);
}

namespace {

void writePose(cv::FileStorage& fs, const std::string& r_key, const std::string& t_key, const Pose& p) {
  cv::Mat R(3, 3, CV_64F), T(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R.at<double>(i, j) = p.linear()(i, j);
    T.at<double>(i) = p.translation()(i);
  }
  fs << r_key << R << t_key << T;
}

void writeNotes(cv::FileStorage& fs, const CalibrationFileNotes& notes) {
  if (!notes.board.empty()) fs << "board" << notes.board;
  if (!notes.flags.empty()) fs << "flags_text" << notes.flags;
  if (!notes.views.empty()) {
    fs << "views" << "[";
    for (const auto& v : notes.views) fs << v;
    fs << "]";
  }
}

}  // namespace

void writeCameraFields(cv::FileStorage& fs, const std::string& prefix, const CameraModel& c) {
  fs << prefix + "image_width" << c.width << prefix + "image_height" << c.height;
  fs << prefix + "camera_matrix" << cameraMatrix(c);
  fs << prefix + "distortion_coefficients" << (cv::Mat_<double>(5, 1) << c.k1, c.k2, c.p1, c.p2, c.k3);
}

void saveCameraCalibration(const std::string& path, const CameraCalibration& c, const CalibrationFileNotes& notes) {
  writeCalibrationYaml(path, [&](cv::FileStorage& fs) {
    fs << "nframes" << static_cast<int>(c.per_view_rms.size());
    writeCameraFields(fs, "", c.camera);
    fs << "avg_reprojection_error" << c.rms;
    fs << "per_view_reprojection_errors" << cv::Mat(c.per_view_rms, true);
    fs << "std_deviations_intrinsics" << cv::Mat(std::vector<double>(c.stddev.begin(), c.stddev.end()), true);
    writeNotes(fs, notes);
  });
}

void saveStereoCalibration(const std::string& path, const StereoCalibration& s, const CalibrationFileNotes& notes) {
  writeCalibrationYaml(path, [&](cv::FileStorage& fs) {
    // The keys of OpenCV's stereo_calib sample: M1 D1 M2 D2 (intrinsics.yml), R T (extrinsics.yml).
    fs << "image_width" << s.left_camera.width << "image_height" << s.left_camera.height;
    fs << "M1" << cameraMatrix(s.left_camera) << "D1" << (cv::Mat_<double>(5, 1) << s.left_camera.k1, s.left_camera.k2, s.left_camera.p1, s.left_camera.p2, s.left_camera.k3);
    fs << "M2" << cameraMatrix(s.right_camera) << "D2" << (cv::Mat_<double>(5, 1) << s.right_camera.k1, s.right_camera.k2, s.right_camera.p1, s.right_camera.p2, s.right_camera.k3);
    writePose(fs, "R", "T", s.right_from_left);
    fs << "avg_reprojection_error" << s.rms;
    fs << "per_view_reprojection_errors" << cv::Mat(s.per_view_rms, true);
    fs << "rotation_sd_deg" << s.rotation_sd_deg << "translation_sd_m" << s.translation_sd_m;
    writeNotes(fs, notes);
  });
}

void saveRgbdCalibration(const std::string& path, const RgbdCalibration& r, const CalibrationFileNotes& notes) {
  writeCalibrationYaml(path, [&](cv::FileStorage& fs) {
    // The colour camera under the camera file's keys, so loadCameraCalibration reads it.
    writeCameraFields(fs, "", r.color);
    fs << "avg_reprojection_error" << r.color_rms;
    writeCameraFields(fs, "depth_", r.depth);
    writePose(fs, "R", "T", r.depth_to_color);  // x_color = R x_depth + T
    fs << "disparity_c0" << r.disparity.c0 << "disparity_c1" << r.disparity.c1;
    fs << "disparity_alpha0" << r.disparity.alpha0 << "disparity_alpha1" << r.disparity.alpha1;
    fs << "disparity_rms" << r.disparity_rms << "disparity_rms_without_distortion" << r.disparity_rms_before;
    if (r.ir_rms > 0) fs << "ir_reprojection_error" << r.ir_rms;
    if (!r.disparity.distortion.empty()) fs << "disparity_distortion" << r.disparity.distortion;
    writeNotes(fs, notes);
  });
}

void saveZoomLensFit(const std::string& path, const ZoomLensFit& fit, const std::vector<ZoomCalibrationSample>& samples,
                     const std::optional<FocusTable>& table) {
  writeCalibrationYaml(path, [&](cv::FileStorage& fs) {
    fs << "model" << "p = K0 + K1 z + K2 f + K3 z^2 + K4 f^2 + K5 z f (seed 000 Eq. 1)";
    const std::pair<const char*, const ZoomPolynomial*> terms[] = {{"fx", &fit.lens.fx}, {"fy", &fit.lens.fy}, {"ox", &fit.lens.ox},
                                                                   {"oy", &fit.lens.oy}, {"k1", &fit.lens.k1}, {"k2", &fit.lens.k2},
                                                                   {"k3", &fit.lens.k3}};
    for (const auto& [name, poly] : terms) fs << name << cv::Mat(std::vector<double>(poly->k.data(), poly->k.data() + 6), true);
    fs << "rank" << fit.rank;
    fs << "residual_rms" << cv::Mat(std::vector<double>(fit.residual_rms.begin(), fit.residual_rms.end()), true);
    fs << "leave_one_out_fx" << cv::Mat(fit.leave_one_out_fx, true);
    fs << "samples" << "[";
    for (const auto& s : samples) {
      fs << "{" << "zoom" << s.zoom << "focus" << s.focus << "fx" << s.camera.fx << "fy" << s.camera.fy << "ox" << s.camera.cx
         << "oy" << s.camera.cy << "}";
    }
    fs << "]";
    if (table) {
      fs << "focus_table_distance" << table->distance;
      fs << "focus_table_line" << (cv::Mat_<double>(1, 2) << table->a, table->b);
      fs << "focus_table_residual_rms" << table->residual_rms;
      std::vector<double> sharpest;
      for (const auto& f : table->sharpest) sharpest.push_back(f.value_or(-1.0));
      fs << "focus_table_zoom" << cv::Mat(table->zoom, true);
      fs << "focus_table_sharpest" << cv::Mat(sharpest, true);
    }
  });
}

void saveRobotMarkerCalibration(const std::string& path, const RobotMarkerCalibration& r, const CalibrationFileNotes& notes) {
  writeCalibrationYaml(path, [&](cv::FileStorage& fs) {
    writePose(fs, "R_camera_from_base", "T_camera_from_base", r.camera_from_base);
    writePose(fs, "R_hand_from_marker", "T_hand_from_marker", r.hand_from_marker);
    fs << "marker_centre_in_hand" << (cv::Mat_<double>(3, 1) << r.marker_centre_in_hand.x(), r.marker_centre_in_hand.y(), r.marker_centre_in_hand.z());
    fs << "avg_reprojection_error" << r.rms;
    fs << "per_view_reprojection_errors" << cv::Mat(r.per_sample_rms, true);
    fs << "closed_form_position_rms_m" << r.closed_form_position_rms;
    writeNotes(fs, notes);
  });
}

CameraFile loadCameraCalibration(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw FileError({{path, 0, "", "cannot be opened"}});
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ | cv::FileStorage::FORMAT_AUTO);
  } catch (const cv::Exception& e) {
    throw FileError({{path, 0, "", "is not a readable OpenCV YAML/XML file: " + e.err}});
  }
  if (!fs.isOpened()) throw FileError({{path, 0, "", "is not a readable OpenCV YAML/XML file"}});

  CameraFile out;
  std::vector<FileIssue> issues;
  auto issue = [&](const std::string& field, const std::string& message) { issues.push_back({path, 0, field, message}); };
  auto readSize = [&](const char* key, int& v) {
    const cv::FileNode n = fs[key];
    if (n.empty()) issue(key, "missing required field");
    else if (!n.isInt() || static_cast<int>(n) <= 0) issue(key, "must be a positive whole number of pixels");
    else v = static_cast<int>(n);
  };
  readSize("image_width", out.camera.width);
  readSize("image_height", out.camera.height);

  auto readMat = [&](const char* key, cv::Mat& m) -> bool {
    const cv::FileNode n = fs[key];
    if (n.empty()) {
      issue(key, "missing required field");
      return false;
    }
    try {
      n >> m;
    } catch (const cv::Exception&) {
      m.release();
    }
    if (m.empty()) {
      issue(key, "must be an opencv-matrix");
      return false;
    }
    m.convertTo(m, CV_64F);
    return true;
  };
  cv::Mat K, D;
  if (readMat("camera_matrix", K)) {
    if (K.rows != 3 || K.cols != 3) {
      issue("camera_matrix", "must be 3x3, is " + std::to_string(K.rows) + "x" + std::to_string(K.cols));
    } else {
      const double fx = K.at<double>(0, 0), fy = K.at<double>(1, 1);
      if (!(fx > 0) || !(fy > 0)) issue("camera_matrix", "focal lengths fx, fy must be positive");
      if (K.at<double>(0, 1) != 0) issue("camera_matrix", "has skew; GazeLab's camera model has none");
      if (K.at<double>(1, 0) != 0 || K.at<double>(2, 0) != 0 || K.at<double>(2, 1) != 0 || K.at<double>(2, 2) != 1)
        issue("camera_matrix", "is not an intrinsic matrix (bottom row 0 0 1, zero below the diagonal)");
      out.camera.fx = fx;
      out.camera.fy = fy;
      out.camera.cx = K.at<double>(0, 2);
      out.camera.cy = K.at<double>(1, 2);
      if (out.camera.cx < 0 || out.camera.cx > out.camera.width || out.camera.cy < 0 || out.camera.cy > out.camera.height)
        issue("camera_matrix", "principal point lies outside the image");
    }
  }
  if (readMat("distortion_coefficients", D)) {
    const int n = static_cast<int>(D.total());
    if ((D.rows != 1 && D.cols != 1) || (n != 4 && n != 5)) {
      issue("distortion_coefficients", "must hold 4 or 5 values (k1 k2 p1 p2 [k3]), holds " + std::to_string(n));
    } else {
      const double* d = D.ptr<double>();
      out.camera.k1 = d[0];
      out.camera.k2 = d[1];
      out.camera.p1 = d[2];
      out.camera.p2 = d[3];
      out.camera.k3 = n == 5 ? d[4] : 0.0;
      for (int i = 0; i < n; ++i)
        if (!std::isfinite(d[i])) issue("distortion_coefficients", "holds a value that is not a number");
    }
  }
  const cv::FileNode avg = fs["avg_reprojection_error"];
  if (!avg.empty()) {
    if (!avg.isReal() && !avg.isInt()) issue("avg_reprojection_error", "must be a number");
    else if (static_cast<double>(avg) < 0) issue("avg_reprojection_error", "must not be negative");
    else out.avg_reprojection_error = static_cast<double>(avg);
  }
  const cv::FileNode per = fs["per_view_reprojection_errors"];
  if (!per.empty()) {
    cv::Mat p;
    try {
      per >> p;
    } catch (const cv::Exception&) {
      p.release();
    }
    if (p.empty() || (p.rows != 1 && p.cols != 1)) {
      issue("per_view_reprojection_errors", "must be a column of numbers");
    } else {
      p.convertTo(p, CV_64F);
      out.per_view_reprojection_errors.assign(p.ptr<double>(), p.ptr<double>() + p.total());
    }
  }
  if (!issues.empty()) throw FileError(issues);
  return out;
}

void exportRosCameraInfo(const std::string& path, const CameraModel& c, const std::string& camera_name) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    if (!out) throw FileError({{path, 0, "", "cannot be written"}});
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "image_width: %d\nimage_height: %d\ncamera_name: %s\n"
                  "camera_matrix:\n  rows: 3\n  cols: 3\n  data: [%.10g, 0, %.10g, 0, %.10g, %.10g, 0, 0, 1]\n"
                  "distortion_model: plumb_bob\n"
                  "distortion_coefficients:\n  rows: 1\n  cols: 5\n  data: [%.10g, %.10g, %.10g, %.10g, %.10g]\n"
                  "rectification_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                  "projection_matrix:\n  rows: 3\n  cols: 4\n  data: [%.10g, 0, %.10g, 0, 0, %.10g, %.10g, 0, 0, 0, 1, 0]\n",
                  c.width, c.height, camera_name.c_str(), c.fx, c.cx, c.fy, c.cy, c.k1, c.k2, c.p1, c.p2, c.k3, c.fx, c.cx, c.fy, c.cy);
    out << buf;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw FileError({{path, 0, "", "cannot be written"}});
    }
  }
  commit(tmp, path);
}

}  // namespace gazelab

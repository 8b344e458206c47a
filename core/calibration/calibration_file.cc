#include "calibration/calibration_file.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

#include <cmath>

#include <opencv2/core.hpp>

#include "calibration/camera_calibration.h"
#include "calibration/rgbd_calibration.h"
#include "calibration/rgbd_calibration_check.h"
#include "calibration/robot_marker.h"
#include "calibration/stereo_calibration.h"
#include "calibration/zoom_lens_fit.h"
#include "config/key_value_file.h"
#include "util/text_file.h"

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
    if (s.vergence_reference) fs << "vergence_reference_rad" << cv::Mat(std::vector<double>{(*s.vergence_reference)[0], (*s.vergence_reference)[1]}, true);
    writeNotes(fs, notes);
  });
}

void saveRgbdCalibration(const std::string& path, const RgbdCalibration& r, const CalibrationFileNotes& notes, const SplitHalfCheck* split_half) {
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
    const RgbdUncertainty& sd = r.stddev;
    fs << "depth_std_deviations_intrinsics" << cv::Mat(std::vector<double>(sd.depth_intrinsics.begin(), sd.depth_intrinsics.end()), true);
    fs << "depth_distortion_fitted" << static_cast<int>(r.depth_distortion_fitted);
    fs << "disparity_std_deviations" << (cv::Mat_<double>(3, 1) << sd.disparity[0], sd.disparity[1], sd.alpha1);  // c0 c1 alpha1
    fs << "R_std_deviations_rad" << cv::Mat(std::vector<double>(sd.rotation.begin(), sd.rotation.end()), true);  // rotation vector
    fs << "T_std_deviations" << cv::Mat(std::vector<double>(sd.translation.begin(), sd.translation.end()), true);
    fs << "round_costs" << cv::Mat(r.round_costs, true) << "best_round" << r.best_round << "stop_reason" << r.stop_reason;
    if (split_half) {
      fs << "split_half" << "{" << "odd_views" << static_cast<int>(split_half->odd_views) << "even_views" << static_cast<int>(split_half->even_views);
      fs << "agree" << static_cast<int>(split_half->agree()) << "rows" << "[";
      for (const auto& row : split_half->rows)
        fs << "{" << "name" << row.name << "odd" << row.odd << "odd_sd" << row.odd_sd << "even" << row.even << "even_sd" << row.even_sd
           << "sigmas" << row.sigmas() << "}";
      fs << "]" << "}";
    }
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

namespace {

// Reads a calibration file's fields, collecting every problem with its field before throwing.
class FieldReader {
 public:
  explicit FieldReader(const std::string& path) : path_(path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw FileError({{path, 0, "", "cannot be opened"}});
    // Judged before OpenCV's parser sees it: a bad version line made it loop for ever (found by
    // the fuzzer), so only text that starts as OpenCV's own YAML or XML does is handed over.
    const std::string text = readTextFile(path, 64 << 20, "a calibration file");
    const bool yaml = text.rfind("%YAML:1.0\n", 0) == 0 || text.rfind("%YAML 1.0\n", 0) == 0 || text.rfind("%YAML:1.0\r\n", 0) == 0;
    const bool xml = text.rfind("<?xml", 0) == 0;
    if (!yaml && !xml) throw FileError({{path, 1, "", "does not start as an OpenCV YAML (%YAML:1.0) or XML file does"}});
    const auto control = std::find_if(text.begin(), text.end(), [](char ch) {
      const auto u = static_cast<unsigned char>(ch);
      return u < 0x20 && u != '\n' && u != '\r' && u != '\t';
    });
    if (control != text.end())
      throw FileError({{path, static_cast<int>(1 + std::count(text.begin(), control, '\n')), "", "holds a control byte: not a text file"}});
    try {
      fs_.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | (xml ? cv::FileStorage::FORMAT_XML : cv::FileStorage::FORMAT_YAML));
    } catch (const cv::Exception& e) {
      throw FileError({{path, 0, "", "is not a readable OpenCV YAML/XML file: " + e.err}});
    } catch (const std::exception& e) {  // OpenCV's parser also throws the standard library's (length_error)
      throw FileError({{path, 0, "", std::string("is not a readable OpenCV YAML/XML file: ") + e.what()}});
    }
    if (!fs_.isOpened()) throw FileError({{path, 0, "", "is not a readable OpenCV YAML/XML file"}});
    // A top level that is not a map of keys would make every look-up throw OpenCV's assertion.
    if (!fs_.root().isMap()) throw FileError({{path, 0, "", "holds no map of keys: not a calibration file"}});
  }

  void issue(const std::string& field, const std::string& message) { issues_.push_back({path_, 0, field, message}); }
  bool has(const std::string& key) const { return !fs_[key].empty(); }
  void finish() const {
    if (!issues_.empty()) throw FileError(issues_);
  }

  // An opencv-matrix as CV_64F; empty (and said so when required) where it is not one.
  cv::Mat matrix(const std::string& key, bool required = true) {
    const cv::FileNode n = fs_[key];
    cv::Mat m;
    if (n.empty()) {
      if (required) issue(key, "missing required field");
      return m;
    }
    // Its declared size judged before OpenCV allocates it: rows and cols whole and small enough,
    // and as many values as they say (a cut "cols:" made OpenCV ask for 48 GB).
    const cv::FileNode rows = n.isMap() ? n["rows"] : cv::FileNode(), cols = n.isMap() ? n["cols"] : cv::FileNode();
    const cv::FileNode data = n.isMap() ? n["data"] : cv::FileNode();
    if (!rows.isInt() || !cols.isInt() || !data.isSeq()) {
      issue(key, "must be an opencv-matrix (rows, cols, dt, data)");
      return m;
    }
    const long long r = static_cast<int>(rows), c = static_cast<int>(cols);
    if (r < 1 || c < 1 || r > 16384 || c > 16384 || r * c > (1LL << 24) || static_cast<long long>(data.size()) != r * c) {
      issue(key, "declares " + std::to_string(r) + "x" + std::to_string(c) + " values and holds " + std::to_string(data.size()) +
                     " (an opencv-matrix of at most 2^24 values, as many as it declares)");
      return m;
    }
    try {
      n >> m;
    } catch (const std::exception&) {  // cv::Exception or the standard library's
      m.release();
    }
    if (m.empty()) {
      issue(key, "must be an opencv-matrix");
      return m;
    }
    m.convertTo(m, CV_64F);
    for (size_t i = 0; i < m.total(); ++i)
      if (!std::isfinite(m.ptr<double>()[i])) {
        issue(key, "holds a value that is not a number");
        return cv::Mat();
      }
    return m;
  }

  // A row or column of exactly `n` numbers (any count when n is 0).
  std::optional<std::vector<double>> values(const std::string& key, size_t n, bool required = true) {
    const cv::Mat m = matrix(key, required);
    if (m.empty()) return std::nullopt;
    if ((m.rows != 1 && m.cols != 1) || (n > 0 && m.total() != n)) {
      issue(key, n > 0 ? "must hold " + std::to_string(n) + " values in a row or column, holds " + std::to_string(m.rows) + "x" + std::to_string(m.cols)
                       : "must be a row or column of numbers");
      return std::nullopt;
    }
    return std::vector<double>(m.ptr<double>(), m.ptr<double>() + m.total());
  }

  std::optional<double> number(const std::string& key, bool required = true) {
    const cv::FileNode n = fs_[key];
    if (n.empty()) {
      if (required) issue(key, "missing required field");
      return std::nullopt;
    }
    if ((!n.isReal() && !n.isInt()) || !std::isfinite(static_cast<double>(n))) {
      issue(key, "must be a number");
      return std::nullopt;
    }
    return static_cast<double>(n);
  }

  int size(const std::string& key) {
    const cv::FileNode n = fs_[key];
    if (n.empty()) issue(key, "missing required field");
    else if (!n.isInt() || static_cast<int>(n) <= 0 || static_cast<int>(n) > 16384) issue(key, "must be a whole number of pixels, 1..16384");
    else return static_cast<int>(n);
    return 0;
  }

  // A camera: its image size, 3x3 intrinsic matrix and k1 k2 p1 p2 [k3].
  CameraModel camera(const std::string& width_key, const std::string& height_key, const std::string& k_key, const std::string& d_key) {
    CameraModel c;
    c.width = size(width_key);
    c.height = size(height_key);
    const cv::Mat K = matrix(k_key);
    if (!K.empty()) {
      if (K.rows != 3 || K.cols != 3) {
        issue(k_key, "must be 3x3, is " + std::to_string(K.rows) + "x" + std::to_string(K.cols));
      } else {
        c.fx = K.at<double>(0, 0);
        c.fy = K.at<double>(1, 1);
        c.cx = K.at<double>(0, 2);
        c.cy = K.at<double>(1, 2);
        if (K.at<double>(0, 1) != 0) issue(k_key, "has skew; GazeLab's camera model has none");
        if (K.at<double>(1, 0) != 0 || K.at<double>(2, 0) != 0 || K.at<double>(2, 1) != 0 || K.at<double>(2, 2) != 1)
          issue(k_key, "is not an intrinsic matrix (bottom row 0 0 1, zero below the diagonal)");
      }
    }
    const cv::Mat D = matrix(d_key);
    if (!D.empty()) {
      const int n = static_cast<int>(D.total());
      if ((D.rows != 1 && D.cols != 1) || (n != 4 && n != 5)) {
        issue(d_key, "must hold 4 or 5 values (k1 k2 p1 p2 [k3]), holds " + std::to_string(n));
      } else {
        const double* d = D.ptr<double>();
        c.k1 = d[0];
        c.k2 = d[1];
        c.p1 = d[2];
        c.p2 = d[3];
        c.k3 = n == 5 ? d[4] : 0.0;
      }
    }
    if (c.width > 0 && c.height > 0 && !K.empty() && !D.empty())
      for (const auto& p : cameraModelProblems(c)) issue(p.part == "distortion" ? d_key : p.part == "size" ? width_key : k_key, p.message);
    return c;
  }

  // A rigid transform: R a rotation matrix (orthonormal within 1e-6, determinant +1), T 3 values.
  Pose pose(const std::string& r_key, const std::string& t_key) {
    Pose p = Pose::Identity();
    const cv::Mat R = matrix(r_key);
    if (!R.empty()) {
      if (R.rows != 3 || R.cols != 3) {
        issue(r_key, "must be 3x3, is " + std::to_string(R.rows) + "x" + std::to_string(R.cols));
      } else {
        Eigen::Matrix3d r;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) r(i, j) = R.at<double>(i, j);
        if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || r.determinant() < 0)
          issue(r_key, "is not a rotation matrix (orthonormal, determinant +1)");
        p.linear() = r;
      }
    }
    if (const auto t = values(t_key, 3)) p.translation() = Eigen::Vector3d((*t)[0], (*t)[1], (*t)[2]);
    return p;
  }

  // The optional non-negative error and per-view errors most files carry.
  double error(const std::string& key) {
    const auto v = number(key, false);
    if (v && *v < 0) issue(key, "must not be negative");
    return v && *v >= 0 ? *v : -1;
  }
  std::vector<double> errors(const std::string& key) { return values(key, 0, false).value_or(std::vector<double>{}); }

 private:
  std::string path_;
  cv::FileStorage fs_;
  std::vector<FileIssue> issues_;
};

}  // namespace

CameraFile loadCameraCalibration(const std::string& path) {
  FieldReader in(path);
  CameraFile out;
  out.camera = in.camera("image_width", "image_height", "camera_matrix", "distortion_coefficients");
  out.avg_reprojection_error = in.error("avg_reprojection_error");
  out.per_view_reprojection_errors = in.errors("per_view_reprojection_errors");
  in.finish();
  return out;
}

StereoCalibration loadStereoCalibration(const std::string& path) {
  FieldReader in(path);
  StereoCalibration out;
  out.left_camera = in.camera("image_width", "image_height", "M1", "D1");
  out.right_camera = in.camera("image_width", "image_height", "M2", "D2");
  out.right_from_left = in.pose("R", "T");
  out.rms = in.error("avg_reprojection_error");
  out.per_view_rms = in.errors("per_view_reprojection_errors");
  out.rotation_sd_deg = in.error("rotation_sd_deg");
  out.translation_sd_m = in.error("translation_sd_m");
  if (const auto v = in.values("vergence_reference_rad", 2, false)) {
    if (std::abs((*v)[0]) > kPi / 2 || std::abs((*v)[1]) > kPi / 2) in.issue("vergence_reference_rad", "must be two joint angles within +-pi/2 rad");
    else out.vergence_reference = std::array<double, 2>{(*v)[0], (*v)[1]};
  }
  in.finish();
  return out;
}

RgbdCalibration loadRgbdCalibration(const std::string& path) {
  FieldReader in(path);
  RgbdCalibration out;
  out.color = in.camera("image_width", "image_height", "camera_matrix", "distortion_coefficients");
  out.depth = in.camera("depth_image_width", "depth_image_height", "depth_camera_matrix", "depth_distortion_coefficients");
  out.depth_to_color = in.pose("R", "T");
  const auto c0 = in.number("disparity_c0"), c1 = in.number("disparity_c1");
  const auto alpha0 = in.number("disparity_alpha0"), alpha1 = in.number("disparity_alpha1");
  if (c0) out.disparity.c0 = *c0;
  if (c1) {
    if (*c1 == 0) in.issue("disparity_c1", "must not be 0 (z = 1 / (c1 d + c0))");
    out.disparity.c1 = *c1;
  }
  if (alpha0) out.disparity.alpha0 = *alpha0;
  if (alpha1) out.disparity.alpha1 = *alpha1;
  const cv::Mat D = in.matrix("disparity_distortion", false);
  if (!D.empty()) {
    if (D.cols != out.depth.width || D.rows != out.depth.height)
      in.issue("disparity_distortion", "must be the depth image's size, " + std::to_string(out.depth.width) + "x" + std::to_string(out.depth.height) +
                                           ", is " + std::to_string(D.cols) + "x" + std::to_string(D.rows));
    else D.convertTo(out.disparity.distortion, CV_32F);
  }
  out.color_rms = in.error("avg_reprojection_error");
  out.disparity_rms = in.error("disparity_rms");
  out.ir_rms = in.error("ir_reprojection_error");
  in.finish();
  return out;
}

ZoomLensFile loadZoomLensFit(const std::string& path) {
  FieldReader in(path);
  ZoomLensFile out;
  const std::pair<const char*, ZoomPolynomial*> terms[] = {{"fx", &out.lens.fx}, {"fy", &out.lens.fy}, {"ox", &out.lens.ox}, {"oy", &out.lens.oy},
                                                           {"k1", &out.lens.k1}, {"k2", &out.lens.k2}, {"k3", &out.lens.k3}};
  for (const auto& [name, poly] : terms)
    if (const auto k = in.values(name, 6))
      for (int i = 0; i < 6; ++i) poly->k(i) = (*k)[static_cast<size_t>(i)];
  if (in.has("focus_table_line")) {
    FocusTable t;
    const auto distance = in.number("focus_table_distance");
    if (distance && *distance <= 0) in.issue("focus_table_distance", "must be positive (m)");
    t.distance = distance.value_or(0);
    if (const auto line = in.values("focus_table_line", 2)) {
      t.a = (*line)[0];
      t.b = (*line)[1];
    }
    t.residual_rms = std::max(0.0, in.error("focus_table_residual_rms"));
    const auto zoom = in.values("focus_table_zoom", 0), sharpest = in.values("focus_table_sharpest", 0);
    if (zoom && sharpest && zoom->size() != sharpest->size()) in.issue("focus_table_sharpest", "must hold one value per focus_table_zoom");
    else if (zoom && sharpest) {
      t.zoom = *zoom;
      for (double f : *sharpest) t.sharpest.push_back(f < 0 ? std::nullopt : std::optional<double>(f));
    }
    out.focus_table = t;
  }
  in.finish();
  return out;
}

RobotMarkerCalibration loadRobotMarkerCalibration(const std::string& path) {
  FieldReader in(path);
  RobotMarkerCalibration out;
  out.camera_from_base = in.pose("R_camera_from_base", "T_camera_from_base");
  out.hand_from_marker = in.pose("R_hand_from_marker", "T_hand_from_marker");
  if (const auto c = in.values("marker_centre_in_hand", 3)) out.marker_centre_in_hand = Eigen::Vector3d((*c)[0], (*c)[1], (*c)[2]);
  out.rms = in.error("avg_reprojection_error");
  out.per_sample_rms = in.errors("per_view_reprojection_errors");
  in.finish();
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

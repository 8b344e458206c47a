#include "config/lab_config.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "config/key_value_file.h"
#include "devices/backends.h"

#ifndef GAZELAB_RESOURCE_DIR
#define GAZELAB_RESOURCE_DIR "resources"
#endif

namespace gazelab {

namespace {

// A device's `backend` key: known to GazeLab and built into this binary.
DeviceBackend readBackend(SectionReader& r, const std::string& device) {
  DeviceBackend b;
  if (!r.has("backend")) return b;
  b.name = r.text("backend");
  b.line = r.line("backend");
  if (const std::string problem = backendProblem(device, b.name); !problem.empty()) r.fail("backend", problem);
  return b;
}

// A calibration file's path, relative to the lab file's folder unless absolute.
LabCalibrationFile readCalibrationPath(SectionReader& r, const std::string& key, const std::string& lab_path) {
  LabCalibrationFile f;
  if (!r.has(key)) return f;
  f.path = r.text(key);
  f.line = r.line(key);
  const std::filesystem::path p(f.path);
  if (p.is_relative()) f.path = (std::filesystem::path(lab_path).parent_path() / p).lexically_normal().string();
  return f;
}

Rgb readColor(SectionReader& r, const std::string& key, std::optional<Rgb> fallback) {
  std::optional<Eigen::Vector3d> fb;
  if (fallback) fb = Eigen::Vector3d(fallback->r, fallback->g, fallback->b);
  const Eigen::Vector3d c = r.vec3(key, fb);
  if ((c.array() < 0).any() || (c.array() > 255).any()) r.fail(key, "colour components must lie within [0, 255]");
  return {c.x(), c.y(), c.z()};
}

void readCamera(SectionReader& r, const std::string& prefix, CameraModel& cam) {
  const Eigen::Vector2i size = r.imageSize(prefix + "size", Eigen::Vector2i(cam.width, cam.height));
  cam.width = size.x();
  cam.height = size.y();
  const Eigen::VectorXd f = r.numbers(prefix + "intrinsics", 4, Eigen::Vector4d(cam.fx, cam.fy, cam.cx, cam.cy));
  cam.fx = f(0); cam.fy = f(1); cam.cx = f(2); cam.cy = f(3);
  Eigen::VectorXd dist0(5);
  dist0 << cam.k1, cam.k2, cam.p1, cam.p2, cam.k3;
  const Eigen::VectorXd d = r.numbers(prefix + "distortion", 5, dist0);
  cam.k1 = d(0); cam.k2 = d(1); cam.p1 = d(2); cam.p2 = d(3); cam.k3 = d(4);
  for (const auto& p : cameraModelProblems(cam)) r.fail(prefix + p.part, p.message);
}


// "setting position setting position ...": at least two rows, settings rising from 0 to 1,
// positions 0..0xFFFF and monotonic.
LensPositionTable readLensTable(SectionReader& r, const std::string& key, const LensPositionTable& fallback) {
  if (!r.has(key)) return fallback;
  std::istringstream in(r.text(key));
  LensPositionTable t;
  for (double setting = 0, position = 0; in >> setting >> position;) t.rows.emplace_back(setting, static_cast<int>(position));
  std::string why;
  if (!in.eof() || t.rows.size() < 2) why = "pairs of a setting (0-1) and a position are needed, at least two";
  else if (t.rows.front().first != 0.0 || t.rows.back().first != 1.0) why = "the settings must run from 0 to 1";
  for (std::size_t k = 0; why.empty() && k < t.rows.size(); ++k) {
    if (t.rows[k].second < 0 || t.rows[k].second > 0xFFFF) why = "a position must lie in 0..65535";
    else if (k > 0 && !(t.rows[k].first > t.rows[k - 1].first)) why = "the settings must rise";
    else if (k > 1 && (t.rows[k].second - t.rows[k - 1].second) * (t.rows[k - 1].second - t.rows[k - 2].second) < 0) why = "the positions must be monotonic";
  }
  if (why.empty() && t.rows.front().second == t.rows.back().second) why = "the positions must change from 0 to 1";
  if (!why.empty()) {
    r.fail(key, why);
    return fallback;
  }
  return t;
}

template <std::size_t N>
std::array<int, N> readIntegers(SectionReader& r, const std::string& key, const std::array<int, N>& fallback, int lo, int hi) {
  if (!r.has(key)) return fallback;
  const Eigen::VectorXd v = r.numbers(key, static_cast<int>(N));
  std::array<int, N> out = fallback;
  for (std::size_t k = 0; k < N; ++k) {
    if (v(static_cast<int>(k)) != std::floor(v(static_cast<int>(k))) || v(static_cast<int>(k)) < lo || v(static_cast<int>(k)) > hi) {
      r.fail(key, "whole numbers in " + std::to_string(lo) + ".." + std::to_string(hi) + " are needed");
      return fallback;
    }
    out[k] = static_cast<int>(v(static_cast<int>(k)));
  }
  return out;
}

void readSerialHead(SectionReader& r, SerialHeadConfig& s) {
  s.servo_port = r.text("servo_port", "", 300);
  if (s.servo_port.empty()) r.fail("servo_port", "a serial head needs the servo chain's line (servo_port = /dev/ttyUSB0)");
  s.servo_baud = r.integer("servo_baud", s.servo_baud, 9600, 4000000);
  s.servo_ids = readIntegers(r, "servo_ids", s.servo_ids, 0, 252);
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if (s.servo_ids[a] == s.servo_ids[b]) r.fail("servo_ids", "each joint needs its own servo ID");
  s.servo_sign = readIntegers(r, "servo_sign", s.servo_sign, -1, 1);
  for (int sign : s.servo_sign)
    if (sign == 0) r.fail("servo_sign", "each sign is 1 or -1");
  s.servo_zero = readIntegers(r, "servo_zero", s.servo_zero, 0, 4095);
  s.servo_rate = r.number("servo_rate", s.servo_rate, 10, 500);
  s.camera_port = r.text("camera_port", "", 300);
  s.camera_baud = r.integer("camera_baud", s.camera_baud, 9600, 38400);
  s.camera_address = readIntegers(r, "camera_address", s.camera_address, 1, 7);
  if (s.camera_address[0] == s.camera_address[1]) r.fail("camera_address", "each camera needs its own VISCA address");
  s.zoom_table = readLensTable(r, "zoom_table", s.zoom_table);
  s.focus_table = readLensTable(r, "focus_table", s.focus_table);
  s.camera_source[0] = r.text("camera_left", s.camera_source[0], 300);
  s.camera_source[1] = r.text("camera_right", s.camera_source[1], 300);
  s.camera_rate = r.number("camera_rate", s.camera_rate, 1, 120);
}

}  // namespace

double ActiveHeadConfig::focusFor(double zoom, double distance) const {
  return std::clamp(focusForDistance(focus_dioptres, zoom, distance), 0.0, 1.0);
}

CameraModel ZoomLens::at(double zoom, double focus, int width, int height) const {
  CameraModel m;
  m.width = width;
  m.height = height;
  m.fx = fx(zoom, focus);
  m.fy = fy(zoom, focus);
  m.cx = ox(zoom, focus);
  m.cy = oy(zoom, focus);
  m.k1 = k1(zoom, focus);
  m.k2 = k2(zoom, focus);
  m.k3 = k3(zoom, focus);
  return m;
}

namespace {

ZoomPolynomial readZoom(SectionReader& r, const std::string& key) {
  ZoomPolynomial p;
  p.k = r.numbers(key, 6);
  return p;
}

}  // namespace

std::string resourceDirectory() {
  if (const char* env = std::getenv("GAZELAB_RESOURCES"); env && *env) return env;
  return GAZELAB_RESOURCE_DIR;
}

std::string robotUrdfPath(const LabConfig& lab) {
  const std::string& urdf = lab.robot_urdf;
  return urdf.empty() || urdf.front() == '/' ? urdf : resourceDirectory() + "/" + urdf;
}

std::string defaultLabFilePath() { return resourceDirectory() + "/labs/default.lab"; }

bool placeObjectOnMarker(LabConfig& lab, const std::string& object, const std::string& marker) {
  const std::string m = marker.rfind("marker:", 0) == 0 ? marker.substr(7) : marker;
  const auto mk = std::find_if(lab.markers.begin(), lab.markers.end(), [&](const TableMarker& x) { return x.name == m; });
  const auto ob = std::find_if(lab.objects.begin(), lab.objects.end(), [&](const SceneObject& x) { return x.name == object; });
  if (mk == lab.markers.end() || ob == lab.objects.end()) return false;
  // A marker lies 1 mm above the table top; a ball's size is its diameter in x.
  const double height = ob->shape == "ball" ? ob->size.x() : ob->size.z();
  ob->position = Eigen::Vector3d(mk->position.x(), mk->position.y(), mk->position.z() - 0.001 + 0.5 * height);
  return true;
}

namespace {

LabConfig fromDocument(const KeyValueDocument& doc) {
  const std::string& path = doc.fileName();
  LabConfig lab;
  std::vector<FileIssue> issues;
  lab.source_file = path;

  static const std::vector<std::string> kKnown = {"lab", "room", "table", "marker", "object", "spot", "screen",
                                                  "distractor", "robot", "kinect", "active_head", "head_control", "participant", "calibrations"};
  static const std::vector<std::string> kSingle = {"lab", "room", "table", "screen", "distractor", "robot",
                                                   "kinect", "active_head", "head_control", "participant", "calibrations"};
  std::map<std::string, int> count;
  for (const Section& s : doc.sections()) {
    if (std::find(kKnown.begin(), kKnown.end(), s.type) == kKnown.end()) {
      issues.push_back({path, s.line, "[" + s.label() + "]", "unknown section"});
      continue;
    }
    const bool single = std::find(kSingle.begin(), kSingle.end(), s.type) != kSingle.end();
    if (single && !s.name.empty()) issues.push_back({path, s.line, "[" + s.label() + "]", "this section takes no name"});
    if (!single && s.name.empty()) issues.push_back({path, s.line, "[" + s.type + "]", "this section needs a name, as [" + s.type + " NAME]"});
    if (++count[s.type] > 1 && single) issues.push_back({path, s.line, "[" + s.type + "]", "section given twice"});
    if (!s.name.empty()) {
      for (const Section& o : doc.sections())
        if (&o != &s && o.type == s.type && o.name == s.name && o.line < s.line)
          issues.push_back({path, s.line, "[" + s.label() + "]", "name used twice"});
    }

    SectionReader r(doc, s, issues);
    if (s.type == "lab") {
      lab.name = r.text("name");
    } else if (s.type == "room") {
      lab.floor_z = r.number("floor_z", lab.floor_z, -3.0, 0.0);
      lab.room_size = r.vec2("size", lab.room_size);
      if ((lab.room_size.array() < 2.0).any()) r.fail("size", "the room must be at least 2 m each way");
      lab.wall_color = readColor(r, "wall_color", lab.wall_color);
      lab.floor_color = readColor(r, "floor_color", lab.floor_color);
    } else if (s.type == "table") {
      lab.table_center = r.vec3("center");
      lab.table_size = r.vec2("size");
      if ((lab.table_size.array() <= 0).any()) r.fail("size", "table size must be positive");
      lab.table_color = readColor(r, "color", lab.table_color);
    } else if (s.type == "marker") {
      TableMarker m;
      m.name = s.name;
      m.position = r.position("position");
      m.radius = r.number("radius", 0.02, 0.002, 0.2);
      m.color = readColor(r, "color", Rgb{20, 20, 20});
      lab.markers.push_back(m);
    } else if (s.type == "object") {
      SceneObject o;
      o.name = s.name;
      o.shape = r.word("shape", {"cube", "box", "cylinder", "ball"});
      o.position = r.position("position");
      o.size = r.vec3("size");
      if ((o.size.array() <= 0).any()) r.fail("size", "object size must be positive");
      o.color = readColor(r, "color", std::nullopt);
      lab.objects.push_back(o);
    } else if (s.type == "spot") {
      NamedPoint p;
      p.name = s.name;
      const Eigen::Vector2d xy = r.vec2("position");
      p.position = Eigen::Vector3d(xy.x(), xy.y(), lab.floor_z);
      lab.floor_spots.push_back(p);
    } else if (s.type == "screen") {
      lab.screen_center = r.vec3("center");
      lab.screen_size = r.vec2("size");
      lab.screen_yaw = r.number("yaw", lab.screen_yaw, -7.0, 7.0);
    } else if (s.type == "distractor") {
      lab.distractor_center = r.vec3("center");
      lab.distractor_size = r.vec2("size");
      lab.distractor_color = readColor(r, "color", lab.distractor_color);
    } else if (s.type == "robot") {
      lab.robot_backend = readBackend(r, "robot");
      lab.robot_urdf = r.text("urdf", lab.robot_urdf);
      if (lab.robot_backend.name == "ros") {
        lab.ros_master = r.text("ros_master", "", 300);
        lab.ros_ip = r.text("ros_ip", "", 100);
        if (!lab.ros_master.empty() && lab.ros_master.rfind("http://", 0) != 0) r.fail("ros_master", "a master's URI, such as http://127.0.0.1:11311");
      }
      lab.robot_remarks_every_s = r.range("remarks_every_s", lab.robot_remarks_every_s, 0.0, 600.0);
      if (lab.robot_remarks_every_s.x() == 0 && lab.robot_remarks_every_s.y() > 0)
        r.fail("remarks_every_s", "0 0 for no remarks, or a range of seconds above 0");
      lab.hand_marker_offset = r.vec3("hand_marker_offset", lab.hand_marker_offset);
      lab.hand_marker_rpy = r.vec3("hand_marker_rpy", lab.hand_marker_rpy);
    } else if (s.type == "kinect") {
      KinectConfig& k = lab.kinect;
      k.backend = readBackend(r, "kinect");
      k.serial = r.text("serial", "", 64);
      k.position = r.position("position");
      k.look_at = r.position("look_at");
      readCamera(r, "color_", k.color);
      readCamera(r, "depth_", k.depth);
      k.depth_to_color_translation = r.vec3("depth_to_color", k.depth_to_color_translation);
      const Eigen::VectorXd c = r.numbers("disparity_c0_c1", 2, Eigen::Vector2d(k.disparity.c0, k.disparity.c1));
      k.disparity.c0 = c(0);
      k.disparity.c1 = c(1);
      if (k.disparity.c1 >= 0) r.fail("disparity_c0_c1", "c1 must be negative (depth grows with raw disparity)");
      const Eigen::VectorXd a = r.numbers("disparity_alpha", 2, Eigen::Vector2d(k.disparity.alpha0, k.disparity.alpha1));
      k.disparity.alpha0 = a(0);
      k.disparity.alpha1 = a(1);
      k.noise_disparity = r.number("noise_disparity", k.noise_disparity, 0.0, 10.0);
      k.pattern_amplitude = r.number("pattern_amplitude", k.pattern_amplitude, 0.0, 20.0);
      const Eigen::VectorXd corr = r.numbers("noise_correlation_px", 2, k.noise_correlation_px);
      if (!(corr.minCoeff() >= 0 && corr.maxCoeff() <= 20)) r.fail("noise_correlation_px", "each sigma must be 0-20 px");
      else k.noise_correlation_px = corr;
      k.missing_readings = r.number("missing_readings", k.missing_readings, 0.0, 0.5);
      k.intrinsics_spread = r.number("intrinsics_spread", k.intrinsics_spread, 0.0, 0.2);
      const Eigen::VectorXd pose = r.numbers("pose_spread", 2, k.pose_spread);
      if (!(pose(0) >= 0 && pose(0) <= 0.2 && pose(1) >= 0 && pose(1) <= 10)) r.fail("pose_spread", "metres 0-0.2 and degrees 0-10 are needed");
      else k.pose_spread = pose;
      k.frame_rate = r.number("frame_rate", k.frame_rate, 1.0, 120.0);
      const bool color_ok = (k.color.width == 640 && k.color.height == 480) || (k.color.width == 1280 && k.color.height == 1024);
      if (!color_ok) r.fail("color_size", "a Kinect v1 gives 640x480 colour, or 1280x1024 in its high-resolution mode");
      if (k.depth.width != 640 || k.depth.height != 480) r.fail("depth_size", "a Kinect v1 gives 640x480 depth");
    } else if (s.type == "active_head") {
      ActiveHeadConfig& h = lab.active_head;
      h.backend = readBackend(r, "active_head");
      h.position = r.position("position");
      h.yaw = r.number("yaw", h.yaw, -7.0, 7.0);
      h.baseline = r.number("baseline", h.baseline, 0.02, 1.0);
      const Eigen::Vector2i size = r.imageSize("image_size", Eigen::Vector2i(h.width, h.height));
      h.width = size.x();
      h.height = size.y();
      h.pan_limits = r.range("pan_limits", h.pan_limits, -3.2, 3.2);
      h.tilt_limits = r.range("tilt_limits", h.tilt_limits, -1.6, 1.6);
      h.vergence_limits = r.range("vergence_limits", h.vergence_limits, -1.6, 1.6);
      h.max_velocity = r.number("max_velocity", h.max_velocity, 0.01, 20.0);
      h.max_acceleration = r.number("max_acceleration", h.max_acceleration, 0.01, 200.0);
      h.lens.fx = readZoom(r, "zoom_fx");
      h.lens.fy = readZoom(r, "zoom_fy");
      h.lens.ox = readZoom(r, "zoom_ox");
      h.lens.oy = readZoom(r, "zoom_oy");
      h.lens.k1 = readZoom(r, "zoom_k1");
      h.lens.k2 = readZoom(r, "zoom_k2");
      h.lens.k3 = readZoom(r, "zoom_k3");
      // The lens must be a camera over the whole range: judged at the four corners of zoom and focus.
      bool judged = false;
      for (double zoom : {0.0, 1.0})
        for (double focus : {0.0, 1.0})
          for (const auto& p : cameraModelProblems(h.lens.at(zoom, focus, h.width, h.height)))
            if (!judged && p.part != "size") {
              r.fail(p.part == "distortion" ? "zoom_k1" : "zoom_fx", p.message + " at zoom " + std::to_string(static_cast<int>(zoom)) + ", focus " +
                                                                          std::to_string(static_cast<int>(focus)));
              judged = true;
            }
      h.lens_spread = r.number("lens_spread", h.lens_spread, 0.0, 0.2);
      h.focus_dioptres = r.vec3("focus_dioptres", h.focus_dioptres);
      h.aperture = r.number("aperture", h.aperture, 0.0, 0.1);
      h.focus_spread = r.number("focus_spread", h.focus_spread, 0.0, 0.3);
      if (h.backend.name == "serial") readSerialHead(r, h.serial);
    } else if (s.type == "calibrations") {
      LabCalibrationFiles& c = lab.calibrations;
      c.rgbd = readCalibrationPath(r, "rgbd", path);
      c.robot_marker = readCalibrationPath(r, "robot_marker", path);
      c.stereo = readCalibrationPath(r, "stereo", path);
      c.zoom_left = readCalibrationPath(r, "zoom_left", path);
      c.zoom_right = readCalibrationPath(r, "zoom_right", path);
    } else if (s.type == "head_control") {
      HeadControlConfig& c = lab.head_control;
      c.handover_s = r.number("handover_ms", c.handover_s * 1000, 10, 1000) / 1000;
      c.watchdog_s = r.number("watchdog_ms", c.watchdog_s * 1000, 20, 2000) / 1000;
      c.zoom_mode = r.word("zoom_mode", {"continuous", "table"}, c.zoom_mode);
      Eigen::VectorXd fallback(5);
      for (int i = 0; i < 5; ++i) fallback(i) = c.zoom_positions[static_cast<size_t>(i)];
      const Eigen::VectorXd z = r.numbers("zoom_positions", 5, fallback);
      for (int i = 0; i < 5; ++i) c.zoom_positions[static_cast<size_t>(i)] = z(i);
      if ((z.array() < 0).any() || (z.array() > 1).any() || !std::is_sorted(z.data(), z.data() + 5) || std::adjacent_find(z.data(), z.data() + 5) != z.data() + 5)
        r.fail("zoom_positions", "five zoom settings within 0..1, increasing, are needed");
      c.face_width_px = r.number("face_width_px", c.face_width_px, 20, 2000);
    } else if (s.type == "participant") {
      ParticipantConfig& p = lab.participant;
      p.mode = r.word("mode", {"seated", "walking"}, p.mode);
      p.seat = r.vec2("seat", p.seat);
      p.seat_eye_height = r.number("seat_eye_height", p.seat_eye_height, -0.5, 1.5);
      p.bias_deg = r.range("bias_deg", p.bias_deg, 0.0, 30.0);
      p.alpha_pan = r.range("alpha_pan", p.alpha_pan, 0.0, 1.0);
      p.alpha_tilt = r.range("alpha_tilt", p.alpha_tilt, 0.0, 1.0);
      p.midline = r.range("midline", p.midline, 0.0, 1.0);
      p.recentre_s = r.range("recentre_s", p.recentre_s, 0.05, 60.0);
      p.speaker_look = r.range("speaker_look", p.speaker_look, 0.0, 1.0);
      p.speaker_latency_s = r.range("speaker_latency_s", p.speaker_latency_s, 0.0, 5.0);
      p.speaker_hold_s = r.range("speaker_hold_s", p.speaker_hold_s, 0.1, 30.0);
      p.dwell_s = r.range("dwell_s", p.dwell_s, 0.1, 60.0);
    }
    r.finish();
  }
  for (const char* required : {"lab", "table", "kinect", "active_head"})
    if (!count[required]) issues.push_back({path, 0, std::string("[") + required + "]", "missing required section"});
  if (lab.markers.size() != 5 && count["table"])
    issues.push_back({path, 0, "[marker]", "the protocols need exactly 5 table markers, found " + std::to_string(lab.markers.size())});
  if (lab.participant.mode == "walking" && lab.floor_spots.empty())
    issues.push_back({path, 0, "[spot]", "a walking participant needs at least one floor spot"});
  if (!issues.empty()) throw FileError(std::move(issues));
  return lab;
}

}  // namespace

LabConfig LabConfig::load(const std::string& path) { return fromDocument(KeyValueDocument::load(path)); }

LabConfig LabConfig::parse(const std::string& text, const std::string& file_name) {
  return fromDocument(KeyValueDocument::parse(text, file_name));
}

int LensPositionTable::positionOf(double setting) const {
  setting = std::clamp(setting, rows.front().first, rows.back().first);
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (setting <= rows[k].first) {
      const double u = (setting - rows[k - 1].first) / (rows[k].first - rows[k - 1].first);
      return static_cast<int>(std::lround(rows[k - 1].second + u * (rows[k].second - rows[k - 1].second)));
    }
  return rows.back().second;
}

double LensPositionTable::settingOf(int position) const {
  const bool rising = rows.back().second > rows.front().second;
  auto before = [rising](int a, int b) { return rising ? a <= b : a >= b; };
  if (before(position, rows.front().second)) return rows.front().first;
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (before(position, rows[k].second) && rows[k].second != rows[k - 1].second) {
      const double u = static_cast<double>(position - rows[k - 1].second) / (rows[k].second - rows[k - 1].second);
      return rows[k - 1].first + u * (rows[k].first - rows[k - 1].first);
    }
  return rows.back().first;
}

}  // namespace gazelab

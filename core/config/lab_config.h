#pragma once
// The lab file: where everything in the lab is, and the nominal (factory) parameters of every
// device. The simulated lab draws each device's true parameters around these nominal values,
// so an estimator that starts from the nominal values does not start at the answer.
// Format and every key: docs/lab-file.md.
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "camera/camera_model.h"
#include "camera/kinect_disparity_model.h"

namespace gazelab {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0-255
};

struct NamedPoint {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

struct TableMarker : NamedPoint {
  double radius = 0.02;
  Rgb color;
};

struct SceneObject : NamedPoint {
  std::string shape;  // cube, box, cylinder, ball
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.06);  // full extents; ball: diameter in x
  Rgb color;
};

// Which backend drives a device (devices/backends.h lists this build's), where its key is.
struct DeviceBackend {
  std::string name = "sim";  // sim, freenect, ros, serial, or none (the lab has no such device)
  int line = 0;              // of its `backend` key in the lab file; 0 when defaulted
};

struct KinectConfig {
  DeviceBackend backend;
  std::string serial;                    // freenect: the device's serial number; empty: the first
  Eigen::Vector3d position{0.15, 0.0, 0.35};
  Eigen::Vector3d look_at{1.6, 0.0, 0.25};
  CameraModel color;
  CameraModel depth;
  Eigen::Vector3d depth_to_color_translation{-0.025, 0.0, 0.0};
  KinectDisparityModel disparity;
  double noise_disparity = 0.5;          // disparity units, one sigma
  double pattern_amplitude = 2.0;        // Ddelta peak, disparity units
  // A real Kinect's disparity errors are not white: they are correlated over several pixels,
  // more along the columns than the rows (Gaussian sigmas, px, horizontal and vertical; 0 0 is
  // white noise), and a share of the pixels on surfaces in range gives no reading, in clumps.
  Eigen::Vector2d noise_correlation_px{0.0, 0.0};
  double missing_readings = 0.0;         // 0..0.5
  double intrinsics_spread = 0.01;       // relative spread of the true intrinsics around nominal
  // How far the simulated Kinect truly stands from its nominal pose (position, look_at): one
  // sigma in metres along each axis and in degrees about each, as a real mount is off the
  // drawing. 0 0: exactly where the lab file says.
  Eigen::Vector2d pose_spread{0.0, 0.0};
  double frame_rate = 30.0;
};

// Seed 000 Eq. 1: p = K0 + K1 z + K2 f + K3 z^2 + K4 f^2 + K5 z f, zoom and focus in [0, 1].
struct ZoomPolynomial {
  Eigen::Matrix<double, 6, 1> k = Eigen::Matrix<double, 6, 1>::Zero();
  double operator()(double zoom, double focus) const {
    return k(0) + k(1) * zoom + k(2) * focus + k(3) * zoom * zoom + k(4) * focus * focus + k(5) * zoom * focus;
  }
};

// One zoom lens: every intrinsic of the camera model as a polynomial in zoom and focus.
struct ZoomLens {
  ZoomPolynomial fx, fy, ox, oy, k1, k2, k3;
  CameraModel at(double zoom, double focus, int width, int height) const;
};

// For a focus law 1 / distance in focus = k0 + k1 focus + k2 zoom: the focus setting that brings
// `distance` (m) into focus at `zoom` (not clamped to the lens's range).
inline double focusForDistance(const Eigen::Vector3d& k, double zoom, double distance) {
  return (1.0 / distance - k.x() - k.z() * zoom) / k.y();
}

// A lens position table: a setting 0..1 (zoom wide to tele, focus near to far) and the device's
// position for it (VISCA's 16-bit zoom and focus positions), piecewise linear between the rows,
// its settings increasing from 0 to 1 and its positions monotonic.
struct LensPositionTable {
  std::vector<std::pair<double, int>> rows;
  int positionOf(double setting) const;     // setting clamped to 0..1
  double settingOf(int position) const;     // clamped to the table's ends
};

// How the serial head's parts are wired (backend = serial; docs/serial-head.md): the servo chain
// and the cameras' VISCA line, and where each camera's images come from.
struct SerialHeadConfig {
  std::string servo_port;          // e.g. /dev/ttyUSB0
  int servo_baud = 1000000;
  std::array<int, 4> servo_ids{1, 2, 3, 4};       // pan, tilt, left and right vergence
  std::array<int, 4> servo_sign{1, 1, 1, 1};      // +1: the servo's ticks grow with the joint angle
  std::array<int, 4> servo_zero{2048, 2048, 2048, 2048};  // ticks at joint angle 0
  double servo_rate = 100;         // Hz of the driver's write-and-read cycle
  std::string camera_port;         // VISCA; empty: the lenses are fixed
  int camera_baud = 9600;
  std::array<int, 2> camera_address{1, 2};        // left, right, as AddressSet numbers the chain
  LensPositionTable zoom_table{{{0.0, 0}, {1.0, 0x4000}}};
  LensPositionTable focus_table{{{0.0, 0xC000}, {1.0, 0x1000}}};
  // Each camera's images: `sim` (the simulated lab renders what a camera on the real head, at
  // its measured joints and lens, sees), or an OpenCV VideoCapture source: a V4L2 device
  // (/dev/video0), a video file or an image sequence (frames/%04d.png).
  std::array<std::string, 2> camera_source{"sim", "sim"};
  double camera_rate = 30;         // Hz; paces image sequences
};

struct ActiveHeadConfig {
  DeviceBackend backend;
  SerialHeadConfig serial;         // backend = serial only
  Eigen::Vector3d position{0.45, 0.0, 0.05};
  double yaw = 0.0;       // rad, pan zero direction in the lab
  double baseline = 0.30; // m between the vergence axes
  int width = 320, height = 240;
  Eigen::Vector2d pan_limits{-2.0, 2.0}, tilt_limits{-0.6, 0.6}, vergence_limits{-0.5, 0.5};  // rad
  double max_velocity = 3.0;      // rad/s, every joint
  double max_acceleration = 20.0; // rad/s^2, every joint
  ZoomLens lens;                  // nominal lens of both cameras
  double lens_spread = 0.01;      // relative spread of the true lens polynomials around nominal
  // The object distance in focus: 1 / distance = a + b focus + c zoom (dioptres), and the blur
  // of what lies at distance z: a Gaussian of sigma = aperture * fx * |1 / z - in focus| pixels.
  Eigen::Vector3d focus_dioptres{2.45, -2.2, -0.1};
  double aperture = 0.0015;
  // The nominal focus setting that brings `distance` (m) into focus at `zoom`, within 0..1.
  double focusFor(double zoom, double distance) const;
  double focus_spread = 0.03;     // relative spread of the true focus law around nominal
};

// How the live loop drives the active head ([head_control], docs/head-control.md).
struct HeadControlConfig {
  double handover_s = 0.060;   // the tracker silent this long: the skin-colour follower takes the head
  double watchdog_s = 0.100;   // no frame this long: the head halts
  std::string zoom_mode = "continuous";  // or "table": the five zoom positions below
  std::array<double, 5> zoom_positions{0.0, 0.25, 0.5, 0.75, 1.0};
  double face_width_px = 150;  // the face's width the zoom keeps in the image
};

struct ParticipantConfig {
  std::string mode = "seated";  // seated or walking
  Eigen::Vector2d seat{1.55, 0.0};
  double seat_eye_height = 0.28; // eye height above the lab origin when seated, m
  Eigen::Vector2d bias_deg{2.0, 6.0};   // magnitude range of the personal gaze bias
  Eigen::Vector2d alpha_pan{0.5, 0.7};  // head share of a pan gaze shift (seed 001 §1)
  Eigen::Vector2d alpha_tilt{0.3, 0.5};
  // The midline effect: a head turning back towards the body's midline stops short of its
  // geometric share by this fraction of the way (0: none), then re-centres with this time constant.
  Eigen::Vector2d midline{0.2, 0.9};
  Eigen::Vector2d recentre_s{1.5, 5.0};
  Eigen::Vector2d dwell_s{0.8, 3.0};    // time on one target in free viewing
  // When the robot speaks: the chance that a participant looks at it (each participant's own,
  // drawn from this range), after a latency from its first word, for a while.
  Eigen::Vector2d speaker_look{0.6, 0.95};
  Eigen::Vector2d speaker_latency_s{0.3, 0.9};
  Eigen::Vector2d speaker_hold_s{1.8, 3.0};
};

// The lab's calibration files ([calibrations]), resolved against the lab file's folder, each
// with the line of its key; empty when the lab has none of that kind.
struct LabCalibrationFile {
  std::string path;
  int line = 0;
};
struct LabCalibrationFiles {
  LabCalibrationFile rgbd, robot_marker, stereo, zoom_left, zoom_right;
};

struct LabConfig {
  std::string source_file;
  std::string name;
  double floor_z = -0.93;
  Eigen::Vector2d room_size{6.0, 5.0};
  Rgb wall_color{170, 180, 190}, floor_color{90, 95, 100};

  Eigen::Vector3d table_center{0.85, 0.0, -0.18};  // centre of the table top
  Eigen::Vector2d table_size{0.8, 1.0};            // along x, along y
  Rgb table_color{235, 235, 230};

  std::vector<TableMarker> markers;
  std::vector<SceneObject> objects;
  std::vector<NamedPoint> floor_spots;

  Eigen::Vector3d screen_center{0.0, 1.1, 0.3};
  Eigen::Vector2d screen_size{0.9, 0.55};
  double screen_yaw = -1.5708;  // rad, direction the screen faces

  Eigen::Vector3d distractor_center{-0.6, -1.2, 0.2};
  Eigen::Vector2d distractor_size{0.35, 0.45};
  Rgb distractor_color{214, 160, 128};

  Eigen::Vector3d robot_base{0, 0, 0};  // the lab frame is the robot's base frame
  std::string robot_urdf = "baxter/baxter_arms.urdf";
  // The simulated robot's remarks in free viewing, one every LO..HI seconds; 0 0: none.
  Eigen::Vector2d robot_remarks_every_s{0.0, 0.0};
  Eigen::Vector3d hand_marker_offset{0.0, 0.0, 0.06};  // the marker's centre in the gripper frame, m
  Eigen::Vector3d hand_marker_rpy{0.0, 0.0, 0.0};      // its orientation there (roll pitch yaw, rad); z out of its face

  DeviceBackend robot_backend;
  // backend = ros: the ROS master to register with (empty: ROS_MASTER_URI) and the address this
  // node gives the others (empty: ROS_IP, else the host's name).
  std::string ros_master, ros_ip;
  KinectConfig kinect;
  ActiveHeadConfig active_head;
  LabCalibrationFiles calibrations;
  ParticipantConfig participant;
  HeadControlConfig head_control;

  // Reads and validates a lab file; every problem found is thrown together as a FileError.
  static LabConfig load(const std::string& path);
  static LabConfig parse(const std::string& text, const std::string& file_name);
};

// The lab file shipped in resources/labs/default.lab (the simulated lab a fresh machine runs).
// Puts an object of the lab on a marker ("marker:m3" or "m3"), standing on the table top and
// centred on it, as an operator places it (E3); false if either is unknown.
bool placeObjectOnMarker(LabConfig& lab, const std::string& object, const std::string& marker);
std::string defaultLabFilePath();
// resources/ of the source tree, or GAZELAB_RESOURCES when set.
std::string resourceDirectory();
// The robot's URDF file: the lab file's `urdf`, relative to resources/ unless absolute.
std::string robotUrdfPath(const LabConfig& lab);

}  // namespace gazelab

#include "devices/serial/serial_active_head.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <stdexcept>

#include "devices/head_limits.h"
#include "devices/serial/dynamixel_bus.h"
#include "devices/serial/visca_protocol.h"

namespace gazelab {

using namespace dynamixel;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerTick = 2 * kPi / 4096;
constexpr double kRadPerSecPerUnit = 0.229 * 2 * kPi / 60;       // goal and present velocity
constexpr double kRadPerSec2PerUnit = 214.577 * 2 * kPi / 3600;  // profile acceleration
// Control table (X-series, Protocol 2.0).
constexpr std::uint16_t kOperatingMode = 11, kVelocityLimit = 44, kMaxPosition = 48, kMinPosition = 52, kTorqueEnable = 64,
                        kGoalVelocity = 104, kProfileAcceleration = 108, kRealtimeTick = 120;
constexpr std::uint8_t kVelocityMode = 1;
constexpr double kReconnectS = 0.5, kCommandTimeoutS = 0.2, kLensAnswerS = 1.0, kInquiryS = 0.1;
const char* const kCameraNames[2] = {"left", "right"};

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Opening a line at most every kReconnectS: the first try at once.
class Reconnect {
 public:
  bool due() {
    const auto now = std::chrono::steady_clock::now();
    if (last_ && now - *last_ < std::chrono::duration<double>(kReconnectS)) return false;
    last_ = now;
    return true;
  }

 private:
  std::optional<std::chrono::steady_clock::time_point> last_;
};

}  // namespace

// The servo chain's side, owned by the driver thread.
struct SerialActiveHead::Servos {
  std::optional<DynamixelBus> bus;
  Reconnect reconnect;
  bool torque_on = false;
  bool lost = false;  // a device_lost is out and its device_back is not
  int servo_in_error = -1;
  std::array<double, 4> last_sent{};
  DeviceClock clock{1000.0, 15};
};

// The cameras' VISCA side, owned by the lens thread.
struct SerialActiveHead::Lenses {
  enum class Kind { Zoom, Focus, ZoomInquiry, FocusInquiry, FocusMode };
  struct Pending {
    Kind kind;
    std::chrono::steady_clock::time_point sent;
  };
  struct Camera {
    int address = 1;
    std::deque<Pending> awaiting;     // sent, not yet acknowledged or answered, in order
    std::map<int, Kind> sockets;      // acknowledged commands by socket, until completion
    int sent_zoom = -1, sent_focus = -1;
    bool zoom_busy = false, focus_busy = false;
    bool inquire_zoom = true;
    std::chrono::steady_clock::time_point last_inquiry{};
    bool silent = false;
  };
  std::optional<SerialPort> port;
  visca::ReplyParser parser;
  std::array<Camera, 2> camera;
  Reconnect reconnect;
  bool lost = false;
  std::thread thread;
};

SerialActiveHead::SerialActiveHead(const ActiveHeadConfig& config, const Clock& clock, std::array<Camera*, 2> cameras)
    : config_(config), clock_(clock), cameras_(cameras), servos_(std::make_unique<Servos>()), lenses_(std::make_unique<Lenses>()) {
  if (config.backend.name != "serial") throw std::invalid_argument("SerialActiveHead: the lab's active head is not on serial lines");
  for (int c = 0; c < 2; ++c) lenses_->camera[c].address = config.serial.camera_address[c];
  state_.zoom = {0, 0};
  state_.focus = {0.5, 0.5};
  thread_ = std::thread([this] { run(); });
  if (!config.serial.camera_port.empty())
    lenses_->thread = std::thread([this] {
      while (!quit_) {
        lensCycle();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    });
}

SerialActiveHead::~SerialActiveHead() {
  quit_ = true;
  if (thread_.joinable()) thread_.join();
  if (lenses_->thread.joinable()) lenses_->thread.join();
  // A head left with its torque on holds wherever it was; leave it at rest instead.
  if (servos_->bus && servos_->torque_on) {
    try {
      std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>> zero, off;
      for (int id : config_.serial.servo_ids) {
        zero.push_back({static_cast<std::uint8_t>(id), le32(0)});
        off.push_back({static_cast<std::uint8_t>(id), {0}});
      }
      servos_->bus->syncWrite(kGoalVelocity, 4, zero);
      servos_->bus->syncWrite(kTorqueEnable, 1, off);
    } catch (const std::exception&) {
    }
  }
}

void SerialActiveHead::event(const std::string& kind, const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  events_.push_back({clock_.now(), kind, detail});
}

void SerialActiveHead::run() {
  const double period = 1.0 / config_.serial.servo_rate;
  auto next = std::chrono::steady_clock::now();
  while (!quit_) {
    servoCycle(period);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(period));
    const auto now = std::chrono::steady_clock::now();
    if (next < now) next = now;  // a slow cycle (a reconnection) is not caught up on
    std::this_thread::sleep_until(next);
  }
}

std::array<double, 4> SerialActiveHead::limitedVelocity(double dt) {
  std::array<double, 4> want{};
  std::array<double, 4> q{};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool fresh = toSeconds(clock_.now() - command_stamp_) <= kCommandTimeoutS;
    if (!latched_ && !stopping_ && fresh) want = command_;
    q = state_.position;
  }
  return limitHeadVelocity(config_, q, want, servos_->last_sent, dt);
}

void SerialActiveHead::servoCycle(double dt) {
  Servos& s = *servos_;
  const SerialHeadConfig& sc = config_.serial;
  std::vector<std::uint8_t> ids;
  for (int id : sc.servo_ids) ids.push_back(static_cast<std::uint8_t>(id));
  auto each = [&](std::uint16_t address, std::uint16_t length, auto value) {
    std::vector<std::pair<std::uint8_t, std::vector<std::uint8_t>>> data;
    for (int j = 0; j < 4; ++j) data.push_back({ids[j], value(j)});
    s.bus->syncWrite(address, length, data);
  };
  auto torque = [&](bool on) {
    for (std::uint8_t id : ids) s.bus->write(id, kTorqueEnable, {static_cast<std::uint8_t>(on ? 1 : 0)});
    s.torque_on = on;
  };
  // The servos' own limits, a backstop to the driver's: written with the torque off (EEPROM).
  auto configure = [&]() {
    torque(false);
    const std::array<Eigen::Vector2d, 4> limit = headJointLimits(config_);
    const int velocity_limit = static_cast<int>(std::ceil(config_.max_velocity / kRadPerSecPerUnit));
    const int accel = std::max(1, static_cast<int>(std::floor(config_.max_acceleration / kRadPerSec2PerUnit)));
    for (int j = 0; j < 4; ++j) {
      auto ticks = [&](double q) { return std::clamp(static_cast<int>(std::lround(sc.servo_zero[j] + sc.servo_sign[j] * q / kRadPerTick)), 0, 4095); };
      const int a = ticks(limit[j].x()), b = ticks(limit[j].y());
      s.bus->write(ids[j], kOperatingMode, {kVelocityMode});
      s.bus->write(ids[j], kVelocityLimit, le32(velocity_limit));
      s.bus->write(ids[j], kMaxPosition, le32(std::max(a, b)));
      s.bus->write(ids[j], kMinPosition, le32(std::min(a, b)));
      s.bus->write(ids[j], kProfileAcceleration, le32(accel));
      s.bus->write(ids[j], kGoalVelocity, le32(0));
    }
    s.last_sent = {0, 0, 0, 0};
  };
  auto fault = [&](const std::string& kind, const std::string& why) {
    const bool first = !s.lost;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      servo_problem_ = why;
      latched_ = true;
      state_.velocity = {0, 0, 0, 0};
      if (rearm_request_) {
        rearm_request_ = false;
        rearm_answer_ = why;
        rearmed_.notify_all();
      }
    }
    if (first) event(kind, "active head: " + why + "; its joints are held until the operator re-arms");
    s.lost = true;
  };

  try {
    if (!s.bus) {
      if (!s.reconnect.due()) return;
      s.bus.emplace(SerialPort(sc.servo_port, sc.servo_baud));
      for (std::uint8_t id : ids) s.bus->ping(id);
      configure();
      s.clock.reset();
      bool latched;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        latched = latched_;
        servo_line_open_ = true;
      }
      if (!latched) torque(true);
    }
    // A re-arm: reboot a servo in error, configure every servo again, torque on.
    bool rearm;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      rearm = rearm_request_;
    }
    if (rearm) {
      if (s.servo_in_error >= 0) {
        s.bus->reboot(static_cast<std::uint8_t>(s.servo_in_error));
        s.servo_in_error = -1;
      }
      configure();
      torque(true);
      std::lock_guard<std::mutex> lock(mutex_);
      latched_ = stopping_ = false;
      servo_problem_.clear();
      rearm_request_ = false;
      rearm_answer_.clear();
      command_ = {0, 0, 0, 0};
      rearmed_.notify_all();
    }

    const std::array<double, 4> v = s.torque_on ? limitedVelocity(dt) : std::array<double, 4>{};
    if (s.torque_on) {
      each(kGoalVelocity, 4, [&](int j) { return le32(static_cast<std::int32_t>(std::lround(sc.servo_sign[j] * v[j] / kRadPerSecPerUnit))); });
      s.last_sent = v;
      std::lock_guard<std::mutex> lock(mutex_);
      sent_.push_back({clock_.now(), v});
    }
    const TimestampNs asked = clock_.now();
    const auto answers = s.bus->syncRead(kRealtimeTick, 16, ids);
    const TimestampNs arrived = clock_.now();
    ActiveHeadState measured;
    for (int j = 0; j < 4; ++j) {
      const auto& a = answers[j];
      measured.velocity[j] = sc.servo_sign[j] * readLe32(&a[8]) * kRadPerSecPerUnit;
      measured.position[j] = sc.servo_sign[j] * (readLe32(&a[12]) - sc.servo_zero[j]) * kRadPerTick;
    }
    const DeviceClockSample sample = s.clock.map(static_cast<std::uint64_t>(answers[0][0] | answers[0][1] << 8), asked + (arrived - asked) / 2);
    bool stopped_at_rest = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      measured.stamp = sample.mapped;
      measured.zoom = state_.zoom;
      measured.focus = state_.focus;
      state_ = measured;
      clock_samples_.push_back(sample);
      readings_rate_.tick(arrived);
      if (s.lost) servo_problem_.clear();
      stopped_at_rest = stopping_ && std::all_of(measured.velocity.begin(), measured.velocity.end(), [](double w) { return std::abs(w) < 1e-3; });
    }
    if (s.lost) {
      s.lost = false;
      event("device_back", "active head: the servo chain on " + sc.servo_port + " answers again; it moves when the operator re-arms it");
    }
    if (stopped_at_rest && s.torque_on) torque(false);
  } catch (const SerialLineError& e) {
    s.bus.reset();
    s.torque_on = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      servo_line_open_ = false;
    }
    fault("device_lost", std::string("the servo line is gone: ") + e.what());
  } catch (const DynamixelError& e) {
    if (e.kind == DynamixelError::Kind::Servo && (e.error & kAlertBit)) s.servo_in_error = e.id;
    std::string joint;
    for (int j = 0; j < 4; ++j)
      if (sc.servo_ids[j] == e.id) joint = std::string(" (") + headJointName(static_cast<size_t>(j)) + ")";
    fault(e.kind == DynamixelError::Kind::Servo ? "device_fault" : "device_lost", e.what() + joint);
  }
}

void SerialActiveHead::lensCycle() {
  using Kind = Lenses::Kind;
  Lenses& l = *lenses_;
  const SerialHeadConfig& sc = config_.serial;
  auto problem = [&](const std::string& why) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lens_problem_ = why;
    }
    if (!l.lost) event("device_lost", "active head: " + why);
    l.lost = true;
  };
  auto send = [&](Lenses::Camera& c, const std::vector<std::uint8_t>& m, Kind kind) {
    l.port->write(m.data(), m.size());
    c.awaiting.push_back({kind, std::chrono::steady_clock::now()});
  };
  // Waits for a reply that `want` accepts, dropping others; false after `timeout_s`.
  auto await = [&](double timeout_s, auto want) {
    const auto start = std::chrono::steady_clock::now();
    std::uint8_t buf[64];
    while (secondsSince(start) < timeout_s) {
      while (auto r = l.parser.next())
        if (want(*r)) return true;
      const std::size_t n = l.port->read(buf, sizeof buf, 0.02);
      l.parser.feed(buf, n);
    }
    return false;
  };
  try {
    if (!l.port) {
      if (!l.reconnect.due()) return;
      l.port.emplace(sc.camera_port, sc.camera_baud);
      l.parser = visca::ReplyParser();
      const auto address_set = visca::addressSet();
      l.port->write(address_set.data(), address_set.size());
      int cameras = 0;
      if (!await(kLensAnswerS, [&](const visca::Reply& r) { return r.kind == visca::ReplyKind::Address && (cameras = r.address, true); })) {
        l.port.reset();
        return problem("no camera answers AddressSet on " + sc.camera_port);
      }
      if (cameras < std::max(sc.camera_address[0], sc.camera_address[1])) {
        l.port.reset();
        return problem("AddressSet on " + sc.camera_port + " numbered " + std::to_string(cameras) + " camera(s); the lab names address " +
                       std::to_string(std::max(sc.camera_address[0], sc.camera_address[1])));
      }
      const auto clear = visca::interfaceClear();
      l.port->write(clear.data(), clear.size());
      await(kLensAnswerS, [](const visca::Reply& r) { return r.kind == visca::ReplyKind::InterfaceCleared; });
      for (int k = 0; k < 2; ++k) {
        Lenses::Camera& c = l.camera[k];
        c = Lenses::Camera{};
        c.address = sc.camera_address[k];
        const auto manual = visca::focusManual(c.address);  // focus is the driver's, from distance
        l.port->write(manual.data(), manual.size());
        if (!await(kLensAnswerS, [&](const visca::Reply& r) { return r.address == c.address && r.kind == visca::ReplyKind::Completion; })) {
          l.port.reset();
          return problem(std::string("the ") + kCameraNames[k] + " camera (VISCA address " + std::to_string(c.address) + ") does not answer on " +
                         sc.camera_port);
        }
      }
      {
        std::lock_guard<std::mutex> lock(mutex_);
        lens_problem_.clear();
      }
      if (l.lost) event("device_back", "active head: the cameras on " + sc.camera_port + " answer again");
      l.lost = false;
    }

    std::uint8_t buf[128];
    const std::size_t n = l.port->read(buf, sizeof buf, 0);
    l.parser.feed(buf, n);
    while (auto r = l.parser.next()) {
      const int k = l.camera[0].address == r->address ? 0 : l.camera[1].address == r->address ? 1 : -1;
      if (k < 0) continue;
      Lenses::Camera* c = &l.camera[k];
      c->silent = false;
      auto done = [&](Kind kind) {
        if (kind == Kind::Zoom) c->zoom_busy = false;
        if (kind == Kind::Focus) c->focus_busy = false;
      };
      if (r->kind == visca::ReplyKind::Acknowledge) {
        if (!c->awaiting.empty()) {
          c->sockets[r->socket] = c->awaiting.front().kind;
          c->awaiting.pop_front();
        }
      } else if (r->kind == visca::ReplyKind::Completion && r->socket == 0 && !c->awaiting.empty()) {
        const Kind kind = c->awaiting.front().kind;
        c->awaiting.pop_front();
        if (const auto p = visca::positionOf(r->data)) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (kind == Kind::ZoomInquiry) state_.zoom[k] = sc.zoom_table.settingOf(*p);
          if (kind == Kind::FocusInquiry) state_.focus[k] = sc.focus_table.settingOf(*p);
        }
      } else if (r->kind == visca::ReplyKind::Completion) {
        if (auto it = c->sockets.find(r->socket); it != c->sockets.end()) {
          done(it->second);
          c->sockets.erase(it);
        }
      } else if (r->kind == visca::ReplyKind::Error) {
        std::optional<Kind> kind;
        if (auto it = c->sockets.find(r->socket); r->socket != 0 && it != c->sockets.end()) {
          kind = it->second;
          c->sockets.erase(it);
        } else if (!c->awaiting.empty()) {
          kind = c->awaiting.front().kind;
          c->awaiting.pop_front();
        }
        if (kind) done(*kind);
        event("device_fault", std::string("active head: the ") + kCameraNames[k] + " camera refused " +
                                  (kind == Kind::Zoom ? "a zoom" : kind == Kind::Focus ? "a focus" : "a") + " command: " + visca::errorText(r->error));
      }
    }
    std::array<double, 2> zoom_goal, focus_goal;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      zoom_goal = zoom_goal_;
      focus_goal = focus_goal_;
    }
    for (int k = 0; k < 2; ++k) {
      Lenses::Camera& c = l.camera[k];
      if (!c.awaiting.empty() && secondsSince(c.awaiting.front().sent) > kLensAnswerS) {
        // It has stopped answering: what was in flight is forgotten, and asked again.
        c.awaiting.clear();
        c.sockets.clear();
        c.zoom_busy = c.focus_busy = false;
        c.sent_zoom = c.sent_focus = -1;
        if (!c.silent) event("device_lost", std::string("active head: the ") + kCameraNames[k] + " camera (VISCA address " + std::to_string(c.address) +
                                                ") stopped answering on " + sc.camera_port);
        c.silent = true;
      }
      const int zoom = sc.zoom_table.positionOf(zoom_goal[k]), focus = sc.focus_table.positionOf(focus_goal[k]);
      if (!c.zoom_busy && zoom != c.sent_zoom && c.awaiting.empty()) {
        send(c, visca::zoomDirect(c.address, zoom), Kind::Zoom);
        c.sent_zoom = zoom;
        c.zoom_busy = true;
      }
      if (!c.focus_busy && focus != c.sent_focus && c.awaiting.empty()) {
        send(c, visca::focusDirect(c.address, focus), Kind::Focus);
        c.sent_focus = focus;
        c.focus_busy = true;
      }
      if (c.awaiting.empty() && secondsSince(c.last_inquiry) >= kInquiryS / 2) {
        send(c, c.inquire_zoom ? visca::zoomPositionInquiry(c.address) : visca::focusPositionInquiry(c.address),
             c.inquire_zoom ? Kind::ZoomInquiry : Kind::FocusInquiry);
        c.inquire_zoom = !c.inquire_zoom;
        c.last_inquiry = std::chrono::steady_clock::now();
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const bool silent = l.camera[0].silent || l.camera[1].silent;
    if (silent) lens_problem_ = std::string("the ") + kCameraNames[l.camera[0].silent ? 0 : 1] + " camera does not answer on " + sc.camera_port;
    else lens_problem_.clear();
  } catch (const SerialLineError& e) {
    l.port.reset();
    problem(std::string("the cameras' line is gone: ") + e.what());
  }
}

DeviceStatus SerialActiveHead::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  DeviceStatus s;
  s.name = "Active head (serial: " + config_.serial.servo_port + (config_.serial.camera_port.empty() ? "" : ", " + config_.serial.camera_port) + ")";
  s.connected = servo_line_open_;
  s.fault = !servo_problem_.empty() || !lens_problem_.empty();
  s.message = servo_problem_;
  if (!lens_problem_.empty()) s.message += (s.message.empty() ? "" : "; ") + lens_problem_;
  if (s.message.empty() && latched_) s.message = stopping_ ? "stopped: re-arm to move" : "held after a fault: re-arm to move";
  s.frame_rate = servo_line_open_ && servo_problem_.empty() ? readings_rate_.hz(clock_.now()) : 0.0;
  return s;
}

ActiveHeadState SerialActiveHead::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

void SerialActiveHead::commandVelocity(const std::array<double, 4>& velocity) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (latched_) return;
  command_ = velocity;
  command_stamp_ = clock_.now();
}

void SerialActiveHead::setZoomFocus(HeadCamera camera, double zoom, double focus) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int k = static_cast<int>(camera);
  zoom_goal_[k] = std::clamp(zoom, 0.0, 1.0);
  focus_goal_[k] = std::clamp(focus, 0.0, 1.0);
}

void SerialActiveHead::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stopping_ = latched_ = true;
  command_ = {0, 0, 0, 0};
}

bool SerialActiveHead::latched() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latched_;
}

std::string SerialActiveHead::rearm() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!latched_) return "";
  if (!servo_line_open_) return "cannot re-arm: " + (servo_problem_.empty() ? "the servo line " + config_.serial.servo_port + " is not open yet" : servo_problem_);
  rearm_request_ = true;
  rearm_answer_ = "the head's driver did not answer the re-arm";
  rearmed_.wait_for(lock, std::chrono::seconds(2), [this] { return !rearm_request_; });
  rearm_request_ = false;
  return latched_ ? "cannot re-arm: " + rearm_answer_ : "";
}

std::vector<DeviceEvent> SerialActiveHead::takeEvents() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(events_, {});
}

std::vector<DeviceClockSample> SerialActiveHead::takeClockSamples() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(clock_samples_, {});
}

std::vector<SerialActiveHead::SentCommand> SerialActiveHead::takeSentCommands() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(sent_, {});
}

}  // namespace gazelab

#include "devices/freenect/freenect_kinect.h"

#include <libfreenect.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <mutex>
#include <thread>

#include <opencv2/imgproc.hpp>

#include "devices/freenect/fakenect_dump.h"

namespace gazelab {

namespace {

constexpr std::size_t kQueueFrames = 90;           // three seconds at 30 Hz
constexpr TimestampNs kStallNs = 2 * kNsPerSecond;  // no frame for this long: the device is lost
constexpr std::int32_t kPairTicks = 1'000'000;      // half a frame at 60 MHz

}  // namespace

struct FreenectKinect::Impl {
  explicit Impl(const Clock& c, std::string s) : clock(c), serial(std::move(s)) { status.name = "kinect"; }

  const Clock& clock;
  const std::string serial;
  std::thread thread;
  std::atomic<bool> quit{false};

  mutable std::mutex mutex;  // guards what follows, up to the thread's own
  std::deque<RgbdFrame> queue;
  std::vector<DeviceEvent> events;
  std::vector<DeviceClockSample> clock_samples;
  DeviceStatus status;
  TiltState tilt;
  std::optional<double> tilt_command;
  std::optional<Led> led_command;
  std::int64_t dropped = 0;

  // The thread's own.
  freenect_context* ctx = nullptr;
  freenect_device* dev = nullptr;
  DeviceClock device_clock{kKinectTickRate};
  struct Pending {
    cv::Mat image;
    std::uint32_t ticks = 0;
    TimestampNs arrival = 0;
    bool has = false;
  } depth, color;
  bool streaming = false, lost_once = false;
  TimestampNs last_arrival = 0, last_stamp = 0;
  std::int64_t index = 0;
  int polls = 0;

  void run();
  bool open(std::string& why);
  void close();
  void lose(const std::string& why);
  static void depthCallback(freenect_device* d, void* data, std::uint32_t ticks) { static_cast<Impl*>(freenect_get_user(d))->onDepth(data, ticks); }
  static void videoCallback(freenect_device* d, void* data, std::uint32_t ticks) { static_cast<Impl*>(freenect_get_user(d))->onVideo(data, ticks); }
  void onDepth(void* data, std::uint32_t ticks);
  void onVideo(void* data, std::uint32_t ticks);
  void pair();
  void readTilt();
  void setStatus(bool connected, bool fault, const std::string& message) {
    std::lock_guard lock(mutex);
    status.connected = connected;
    status.fault = fault;
    status.message = message;
    if (!connected) status.frame_rate = 0;
  }
  void sleepFor(TimestampNs ns) {
    for (TimestampNs t = 0; t < ns && !quit; t += 50'000'000) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
};

bool FreenectKinect::Impl::open(std::string& why) {
  if (freenect_init(&ctx, nullptr) < 0) {
    ctx = nullptr;
    why = "libfreenect cannot start (no USB access?)";
    return false;
  }
  freenect_set_log_level(ctx, FREENECT_LOG_FATAL);
  freenect_select_subdevices(ctx, static_cast<freenect_device_flags>(FREENECT_DEVICE_MOTOR | FREENECT_DEVICE_CAMERA));
  const int count = freenect_num_devices(ctx);
  int opened = -1;
  if (count <= 0) {
    why = "no Kinect found";
  } else if (!serial.empty()) {
    opened = freenect_open_device_by_camera_serial(ctx, &dev, serial.c_str());
    if (opened < 0) why = "no Kinect with serial number " + serial + " (" + std::to_string(count) + " found)";
  } else {
    opened = freenect_open_device(ctx, &dev, 0);
    if (opened < 0) why = "a Kinect was found but cannot be opened (in use, or no permission)";
  }
  if (opened < 0) {
    dev = nullptr;
    freenect_shutdown(ctx);
    ctx = nullptr;
    return false;
  }
  freenect_set_user(dev, this);
  freenect_set_depth_callback(dev, &Impl::depthCallback);
  freenect_set_video_callback(dev, &Impl::videoCallback);
  if (freenect_set_video_mode(dev, freenect_find_video_mode(FREENECT_RESOLUTION_MEDIUM, FREENECT_VIDEO_RGB)) < 0 ||
      freenect_set_depth_mode(dev, freenect_find_depth_mode(FREENECT_RESOLUTION_MEDIUM, FREENECT_DEPTH_11BIT)) < 0 ||
      freenect_start_depth(dev) < 0 || freenect_start_video(dev) < 0) {
    why = "the Kinect refused its 640x480 RGB and 11-bit depth modes";
    close();
    return false;
  }
  device_clock.reset();
  depth.has = color.has = false;
  return true;
}

void FreenectKinect::Impl::close() {
  if (dev) {
    freenect_stop_depth(dev);
    freenect_stop_video(dev);
    freenect_close_device(dev);
    dev = nullptr;
  }
  if (ctx) freenect_shutdown(ctx);
  ctx = nullptr;
}

void FreenectKinect::Impl::lose(const std::string& why) {
  close();
  if (streaming) {
    streaming = false;
    lost_once = true;
    std::lock_guard lock(mutex);
    events.push_back({clock.now(), "device_lost", "kinect: " + why + "; the last frame came at " + std::to_string(toSeconds(last_arrival)) + " s"});
  }
  setStatus(false, true, "lost (" + why + "); looking for it again");
}

void FreenectKinect::Impl::onDepth(void* data, std::uint32_t ticks) {
  depth.image = cv::Mat(480, 640, CV_16UC1, data).clone();
  depth.ticks = ticks;
  depth.arrival = clock.now();
  depth.has = true;
  pair();
}

void FreenectKinect::Impl::onVideo(void* data, std::uint32_t ticks) {
  cv::cvtColor(cv::Mat(480, 640, CV_8UC3, data), color.image, cv::COLOR_RGB2BGR);
  color.ticks = ticks;
  color.arrival = clock.now();
  color.has = true;
  pair();
}

void FreenectKinect::Impl::pair() {
  if (!depth.has || !color.has) return;
  const auto apart = static_cast<std::int32_t>(depth.ticks - color.ticks);  // wraps with the counter
  if (std::abs(apart) > kPairTicks) {
    (apart < 0 ? depth : color).has = false;  // the older one has no partner: the other stream skipped it
    return;
  }
  const DeviceClockSample s = device_clock.map(color.ticks, std::max(depth.arrival, color.arrival));
  RgbdFrame f;
  f.stamp = s.mapped;
  f.index = index++;
  f.color = std::move(color.image);
  f.disparity = std::move(depth.image);
  depth.has = color.has = false;
  last_arrival = s.arrival;
  std::lock_guard lock(mutex);
  if (!streaming) {
    streaming = true;
    if (lost_once) events.push_back({f.stamp, "device_back", "kinect: frames again"});
    status.connected = true;
    status.fault = false;
    status.message = serial.empty() ? "streaming" : "streaming (serial " + serial + ")";
  } else if (last_stamp > 0) {
    const double hz = 1e9 / static_cast<double>(std::max<TimestampNs>(1, f.stamp - last_stamp));
    status.frame_rate = status.frame_rate > 0 ? 0.9 * status.frame_rate + 0.1 * hz : hz;
  }
  last_stamp = f.stamp;
  clock_samples.push_back(s);
  queue.push_back(std::move(f));
  if (queue.size() > kQueueFrames) {
    queue.pop_front();
    if (dropped++ % 30 == 0) events.push_back({last_stamp, "frames_dropped", "kinect: nobody took frames for 3 s; the oldest are dropped"});
  }
}

void FreenectKinect::Impl::readTilt() {
  freenect_update_tilt_state(dev);
  freenect_raw_tilt_state* raw = freenect_get_tilt_state(dev);
  if (!raw) return;
  double ax = 0, ay = 0, az = 0;
  freenect_get_mks_accel(raw, &ax, &ay, &az);
  TiltState t;
  t.stamp = clock.now();
  t.tilt_deg = freenect_get_tilt_degs(raw);
  t.accelerometer = Eigen::Vector3d(ax, ay, az);
  t.moving = freenect_get_tilt_status(raw) == TILT_STATUS_MOVING;
  std::lock_guard lock(mutex);
  tilt = t;
}

void FreenectKinect::Impl::run() {
  // The search for a missing device backs off from 1 s to 8 s, and starts again at 1 s once
  // it has delivered frames.
  TimestampNs retry = kNsPerSecond;
  while (!quit) {
    if (!dev) {
      std::string why;
      if (!open(why)) {
        if (!streaming && !lost_once) setStatus(false, true, why);
        sleepFor(retry);
        retry = std::min(2 * retry, 8 * kNsPerSecond);
        continue;
      }
      polls = 0;
    }
    timeval timeout{0, 100'000};
    if (freenect_process_events_timeout(ctx, &timeout) < 0) {
      const bool was_streaming = streaming;
      lose("libfreenect stopped delivering: the device was unplugged, or a fakenect replay ended");
      if (was_streaming) retry = kNsPerSecond;
      sleepFor(retry);
      retry = std::min(2 * retry, 8 * kNsPerSecond);
      continue;
    }
    if (streaming && clock.now() - last_arrival > kStallNs) {
      lose("no frame for 2 s");
      continue;
    }
    std::optional<double> tilt_to;
    std::optional<Led> led_to;
    {
      std::lock_guard lock(mutex);
      std::swap(tilt_to, tilt_command);
      std::swap(led_to, led_command);
    }
    if (tilt_to) freenect_set_tilt_degs(dev, *tilt_to);
    if (led_to) freenect_set_led(dev, static_cast<freenect_led_options>(*led_to));
    if (++polls % 10 == 1) readTilt();
  }
  close();
}

FreenectKinect::FreenectKinect(const KinectConfig& config, const Clock& clock)
    : config_(config), impl_(std::make_unique<Impl>(clock, config.serial)) {
  impl_->setStatus(false, false, "opening");
  impl_->thread = std::thread([this] { impl_->run(); });
}

FreenectKinect::~FreenectKinect() {
  impl_->quit = true;
  if (impl_->thread.joinable()) impl_->thread.join();
}

DeviceStatus FreenectKinect::status() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->status;
}

std::optional<RgbdFrame> FreenectKinect::grab() {
  std::lock_guard lock(impl_->mutex);
  if (impl_->queue.empty()) return std::nullopt;
  RgbdFrame f = std::move(impl_->queue.front());
  impl_->queue.pop_front();
  return f;
}

void FreenectKinect::setTilt(double degrees) {
  std::lock_guard lock(impl_->mutex);
  impl_->tilt_command = std::clamp(degrees, -27.0, 27.0);
}

void FreenectKinect::setLed(Led led) {
  std::lock_guard lock(impl_->mutex);
  impl_->led_command = led;
}

TiltState FreenectKinect::tiltState() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->tilt;
}

std::vector<DeviceEvent> FreenectKinect::takeEvents() {
  std::lock_guard lock(impl_->mutex);
  return std::exchange(impl_->events, {});
}

std::vector<DeviceClockSample> FreenectKinect::takeClockSamples() {
  std::lock_guard lock(impl_->mutex);
  return std::exchange(impl_->clock_samples, {});
}

}  // namespace gazelab

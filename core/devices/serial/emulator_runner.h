#pragma once
// Runs an emulated serial device (ServoChainEmulator, ViscaCameraEmulator) as a device runs:
// stepped every millisecond on a thread of its own, answering whenever asked, and reachable at a
// fixed path, a symbolic link to its pseudo-terminal that follows it when it is unplugged and
// plugged in again (a pty's own name changes then), as udev's /dev/serial/by-id links do.
// with() runs f on the emulator between steps. Throws std::runtime_error when the link cannot
// be made.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

namespace gazelab {

template <typename Emulator>
class EmulatorRunner {
 public:
  template <typename... Args>
  explicit EmulatorRunner(std::string link, Args&&... args) : link_(std::move(link)), emulator_(std::forward<Args>(args)...) {
    relink();
    thread_ = std::thread([this] {
      auto last = std::chrono::steady_clock::now();
      while (!quit_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        const auto now = std::chrono::steady_clock::now();
        std::lock_guard<std::mutex> lock(mutex_);
        emulator_.step(std::chrono::duration<double>(now - last).count());
        last = now;
      }
    });
  }
  ~EmulatorRunner() {
    quit_ = true;
    thread_.join();
    std::error_code ignored;
    std::filesystem::remove(link_, ignored);
  }
  EmulatorRunner(const EmulatorRunner&) = delete;
  EmulatorRunner& operator=(const EmulatorRunner&) = delete;

  const std::string& link() const { return link_; }
  template <typename F>
  auto with(F f) {
    std::lock_guard<std::mutex> lock(mutex_);
    return f(emulator_);
  }
  void unplug() {
    std::lock_guard<std::mutex> lock(mutex_);
    emulator_.unplug();
    std::error_code ignored;
    std::filesystem::remove(link_, ignored);
  }
  void plugIn() {
    std::lock_guard<std::mutex> lock(mutex_);
    emulator_.plugIn();
    relink();
  }

 private:
  void relink() {
    const std::string tmp = link_ + ".new";
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    if (::symlink(emulator_.path().c_str(), tmp.c_str()) != 0 || std::rename(tmp.c_str(), link_.c_str()) != 0)
      throw std::runtime_error("cannot link " + link_ + " to the emulator's line " + emulator_.path());
  }
  std::string link_;
  Emulator emulator_;
  std::mutex mutex_;
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace gazelab

#include "devices/serial/pty_device.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <stdexcept>

namespace gazelab {

PtyDevice::PtyDevice() { plugIn(); }

PtyDevice::~PtyDevice() { unplug(); }

void PtyDevice::plugIn() {
  if (master_ >= 0) return;
  int slave = -1;
  char name[256] = {};
  if (::openpty(&master_, &slave, name, nullptr, nullptr) != 0) {
    master_ = -1;
    throw std::runtime_error("an emulated serial device cannot open a pseudo-terminal");
  }
  termios t{};
  ::tcgetattr(slave, &t);
  ::cfmakeraw(&t);
  ::tcsetattr(slave, TCSANOW, &t);
  ::close(slave);  // the driver opens it by its name
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  ::fcntl(master_, F_SETFD, FD_CLOEXEC);
  path_ = name;
}

void PtyDevice::unplug() {
  if (master_ >= 0) ::close(master_);
  master_ = -1;
  path_.clear();
}

std::vector<std::uint8_t> PtyDevice::readAvailable() {
  std::vector<std::uint8_t> out;
  if (master_ < 0) return out;
  std::uint8_t buf[512];
  for (ssize_t r; (r = ::read(master_, buf, sizeof buf)) > 0;) out.insert(out.end(), buf, buf + r);
  return out;
}

void PtyDevice::write(const std::vector<std::uint8_t>& bytes) {
  for (std::size_t done = 0; master_ >= 0 && done < bytes.size();) {
    const ssize_t w = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (w <= 0) return;
    done += static_cast<std::size_t>(w);
  }
}

}  // namespace gazelab

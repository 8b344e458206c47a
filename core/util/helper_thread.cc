#include "util/helper_thread.h"

#include <stdexcept>
#include <utility>

namespace gazelab {

HelperThread::HelperThread() : thread_([this] { run(); }) {}

HelperThread::~HelperThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void HelperThread::start(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_) throw std::logic_error("HelperThread::start: the previous job was not waited for");
    job_ = std::move(job);
    busy_ = true;
  }
  cv_.notify_all();
}

void HelperThread::wait() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void HelperThread::runBeside(std::function<void()> there, const std::function<void()>& here) {
  start(std::move(there));
  try {
    here();
  } catch (...) {
    wait();
    throw;
  }
  wait();
}

void HelperThread::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return stopping_ || (busy_ && job_); });
    if (stopping_) return;
    std::function<void()> job = std::move(job_);
    job_ = nullptr;
    lock.unlock();
    std::exception_ptr error;
    try {
      job();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    error_ = error;
    busy_ = false;
    cv_.notify_all();
  }
}

}  // namespace gazelab

#pragma once
// One long-lived thread that runs a job while its owner does other work, for work split in two
// every frame (a thread started per frame costs more than it saves).
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace gazelab {

class HelperThread {
 public:
  HelperThread();
  ~HelperThread();
  HelperThread(const HelperThread&) = delete;
  HelperThread& operator=(const HelperThread&) = delete;

  // Starts `job` on the helper; the previous job must have been waited for.
  void start(std::function<void()> job);
  // Waits for the job to end; rethrows what it threw.
  void wait();
  // `there` on the helper while `here` runs on the caller's thread; returns when both have ended
  // (also when `here` throws: `there` may read what the caller is about to unwind), rethrowing
  // what either threw.
  void runBeside(std::function<void()> there, const std::function<void()>& here);

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable cv_;
  std::function<void()> job_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace gazelab

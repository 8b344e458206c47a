#include "util/helper_thread.h"

#include <atomic>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace gazelab {
namespace {

TEST(HelperThread, RunsEachJobOnItsOwnThreadUntilWaitedFor) {
  HelperThread helper;
  const std::thread::id caller = std::this_thread::get_id();
  for (int i = 0; i < 200; ++i) {
    std::atomic<int> ran{0};
    std::thread::id where;
    helper.start([&] {
      where = std::this_thread::get_id();
      ran = i + 1;
    });
    helper.wait();
    EXPECT_EQ(ran, i + 1) << "the job has ended when wait returns";
    EXPECT_NE(where, caller);
  }
}

TEST(HelperThread, RethrowsWhatTheJobThrewAndRunsTheNextOne) {
  HelperThread helper;
  helper.start([] { throw std::runtime_error("render failed"); });
  try {
    helper.wait();
    FAIL() << "the job's exception is rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "render failed");
  }
  bool ran = false;
  helper.start([&] { ran = true; });
  helper.wait();
  EXPECT_TRUE(ran);
  helper.wait();  // nothing running: returns at once
}

TEST(HelperThread, RefusesASecondJobWhileOneRuns) {
  HelperThread helper;
  std::atomic<bool> release{false};
  helper.start([&] {
    while (!release) std::this_thread::yield();
  });
  EXPECT_THROW(helper.start([] {}), std::logic_error);
  release = true;
  helper.wait();
}

}  // namespace
}  // namespace gazelab

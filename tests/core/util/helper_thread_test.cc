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

// runBeside: one job on the helper, the other on the caller's thread; it returns when both have
// ended, also when the caller's throws (the helper's may read what the caller unwinds).
TEST(HelperThread, RunsAJobBesideTheCallersAndWaitsForItAlsoWhenTheCallersThrows) {
  HelperThread helper;
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id there_id, here_id;
  helper.runBeside([&] { there_id = std::this_thread::get_id(); }, [&] { here_id = std::this_thread::get_id(); });
  EXPECT_NE(there_id, caller);
  EXPECT_EQ(here_id, caller);
  std::atomic<bool> release{false}, there_ended{false};
  try {
    helper.runBeside(
        [&] {
          while (!release) std::this_thread::yield();
          there_ended = true;
        },
        [&] {
          release = true;
          throw std::runtime_error("colour failed");
        });
    FAIL() << "the caller's exception is rethrown";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "colour failed");
    EXPECT_TRUE(there_ended) << "the helper's job had ended";
  }
  EXPECT_THROW(helper.runBeside([] { throw std::runtime_error("depth failed"); }, [] {}), std::runtime_error);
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

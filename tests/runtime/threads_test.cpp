#include "skinpose/runtime/threads.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"

namespace skinpose {
namespace {

TEST(Threads, SetsLibTorchThreadCount) {
  EXPECT_GE(hardware_thread_count(), 1);
  set_thread_count(2);
  EXPECT_EQ(thread_count(), 2);
  set_thread_count(1);
  EXPECT_EQ(thread_count(), 1);
  EXPECT_THROW(set_thread_count(0), InvalidInputError);
}

}  // namespace
}  // namespace skinpose

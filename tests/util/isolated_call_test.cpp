#include "skinpose/util/isolated_call.h"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "skinpose/util/byte_stream.h"
#include "skinpose/util/error.h"
#include "support/expect_error.h"
#include "support/sanitizers.h"

namespace skinpose {
namespace {

IsolationLimits small_limits() {
  IsolationLimits limits;
  limits.memory_bytes = std::size_t{256} << 20;
  limits.seconds = 20;
  return limits;
}

std::string call(const std::function<std::string()>& work, const IsolationLimits& limits = small_limits()) {
  return isolated_call(work, limits, "f.dae", "the reader");
}

TEST(IsolatedCall, ReturnsTheChildsBytesAndRunsItInAnotherProcess) {
  const pid_t parent = ::getpid();
  const std::string bytes = call([] {
    ByteWriter out;
    out.put<std::int64_t>(::getpid());
    const std::vector<float> values(200000, 1.5f);  // several pipe buffers' worth
    out.put_array(values.data(), values.size());
    return out.take();
  });
  ByteReader reply(bytes, "reply");
  EXPECT_NE(reply.get<std::int64_t>(), parent);
  std::vector<float> values(reply.get_count(sizeof(float)));
  reply.get_values(values.data(), values.size());
  ASSERT_EQ(values.size(), 200000u);
  EXPECT_EQ(values.back(), 1.5f);
  EXPECT_TRUE(reply.at_end());
}

TEST(IsolatedCall, OurErrorsComeBackWithTheirTypeAndMessage) {
  EXPECT_EQ(test::error_message<ParseError>([] { call([]() -> std::string { throw ParseError("f.dae: bad tag on line 3"); }); }), "f.dae: bad tag on line 3");
  EXPECT_EQ(test::error_message<InvalidInputError>([] { call([]() -> std::string { throw InvalidInputError("f.dae: no mesh"); }); }), "f.dae: no mesh");
  EXPECT_EQ(test::error_message<IoError>([] { call([]() -> std::string { throw IoError("f.dae: gone"); }); }), "f.dae: gone");
  // Anyone else's exception is a ParseError of one line.
  EXPECT_EQ(test::error_message<ParseError>([] { call([]() -> std::string { throw std::runtime_error("vector::reserve\nmore"); }); }),
            "f.dae: the reader failed to read it: vector::reserve");
}

TEST(IsolatedCall, ACrashIsAOneLineError) {
  const std::string message = test::error_message<ParseError>([] {
    call([]() -> std::string {
      std::raise(SIGSEGV);
      return "";
    });
  });
  EXPECT_EQ(message, "f.dae: the reader crashed reading it (Segmentation fault)");
  // The caller goes on.
  EXPECT_EQ(call([] { return std::string("still here"); }), "still here");
}

TEST(IsolatedCall, AnAllocationPastTheLimitIsAOneLineError) {
  const std::string message = test::error_message<ParseError>([] {
    call([] {
      std::vector<char> huge(std::size_t{1} << 30, 1);  // 1 GiB, four times the limit
      return std::string(1, huge.back());
    });
  });
  EXPECT_EQ(message, test::kUnderAddressSanitizer ? "f.dae: the reader stopped without an answer (exit status 1)"
                                                  : "f.dae: the reader needed more than 256 MB to read it (SKINPOSE_READER_MEMORY_MB raises the limit)");
  // The limit is on top of what the child inherits: this process's own memory is not counted.
  const std::vector<char> inherited(std::size_t{384} << 20, 1);
  EXPECT_EQ(call([] { return std::string(std::size_t{16} << 20, 'x'); }).size(), std::size_t{16} << 20);
}

TEST(IsolatedCall, AHangIsKilledAtTheDeadline) {
  IsolationLimits limits = small_limits();
  limits.seconds = 0.3;
  const auto start = std::chrono::steady_clock::now();
  const std::string message = test::error_message<ParseError>([&] {
    call(
        [] {
          std::this_thread::sleep_for(std::chrono::seconds(30));
          return std::string();
        },
        limits);
  });
  EXPECT_EQ(message, "f.dae: the reader took longer than 0.3 s to read it (SKINPOSE_READER_SECONDS raises the limit)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(IsolatedCall, ReaderLimitsComeFromTheEnvironment) {
  ::setenv("SKINPOSE_READER_MEMORY_MB", "100", 1);
  ::setenv("SKINPOSE_READER_SECONDS", "2.5", 1);
  const IsolationLimits limits = reader_limits();
  EXPECT_EQ(limits.memory_bytes, std::size_t{100} << 20);
  EXPECT_EQ(limits.seconds, 2.5);
  ::setenv("SKINPOSE_READER_SECONDS", "soon", 1);
  EXPECT_EQ(test::error_message<InvalidInputError>([] { reader_limits(); }), "SKINPOSE_READER_SECONDS='soon': expected a positive number");
  ::unsetenv("SKINPOSE_READER_MEMORY_MB");
  ::unsetenv("SKINPOSE_READER_SECONDS");
  EXPECT_EQ(reader_limits().seconds, IsolationLimits().seconds);
}

TEST(ByteStream, ACutReplyIsAParseError) {
  ByteWriter out;
  out.put_string("joint");
  const std::string bytes = out.bytes();
  ByteReader whole(bytes, "r");
  EXPECT_EQ(whole.get_string(), "joint");
  ByteReader cut(std::string_view(bytes).substr(0, bytes.size() - 1), "r");
  EXPECT_EQ(test::error_message<ParseError>([&] { cut.get_string(); }), "r: its reader's reply is cut short");
}

}  // namespace
}  // namespace skinpose

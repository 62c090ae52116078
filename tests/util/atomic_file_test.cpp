#include "skinpose/util/atomic_file.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/expect_error.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(AtomicFile, WritesContent) {
  test::ScratchDir dir;
  write_file_atomically(dir.path("a.txt"), [](std::ostream& out) { out << "hello"; });
  EXPECT_EQ(read_file_bytes(dir.path("a.txt")), "hello");
}

TEST(AtomicFile, ThrowingWriterLeavesOldFileAndNoTemporary) {
  test::ScratchDir dir;
  dir.write("a.txt", "old");
  EXPECT_THROW(write_file_atomically(dir.path("a.txt"), [](std::ostream& out) {
                 out << "partial";
                 throw InvalidInputError("stop");
               }),
               InvalidInputError);
  EXPECT_EQ(read_file_bytes(dir.path("a.txt")), "old");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path(""))) ++files;
  EXPECT_EQ(files, 1);
}

TEST(ReadFile, MissingFileMessage) {
  const std::string message = test::error_message<IoError>([&] { read_file_bytes("/nonexistent/skinpose/x.obj"); });
  EXPECT_EQ(message, "/nonexistent/skinpose/x.obj: no such file");
}

}  // namespace
}  // namespace skinpose

#pragma once
/// \file makehuman_suite.h
/// Tests on MakeHuman's real data: the folder (`$SKINPOSE_MAKEHUMAN`, else beside the repo,
/// SKINPOSE_DEFAULT_MAKEHUMAN), and a fixture with one full-resolution body for a whole suite
/// (loading its ~800 targets takes a second) that skips with a message when the data is absent.

#include <cstdlib>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "skinpose/body/makehuman_body.h"

namespace skinpose::test {

inline std::filesystem::path makehuman_directory() {
  const char* from_environment = std::getenv("SKINPOSE_MAKEHUMAN");
  return from_environment ? from_environment : SKINPOSE_DEFAULT_MAKEHUMAN;
}

inline bool has_makehuman_data() { return std::filesystem::exists(makehuman_directory() / "mesh" / "base.obj"); }

#define SKINPOSE_SKIP_WITHOUT_MAKEHUMAN()                                                                                     \
  if (!::skinpose::test::has_makehuman_data())                                                                                \
  GTEST_SKIP() << "MakeHuman data not found at " << ::skinpose::test::makehuman_directory() << " (set SKINPOSE_MAKEHUMAN)"

class MakeHumanSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (has_makehuman_data()) body_ = std::make_unique<MakeHumanBody>(std::make_shared<const MakeHumanData>(makehuman_directory()));
  }
  static void TearDownTestSuite() { body_.reset(); }
  void SetUp() override { SKINPOSE_SKIP_WITHOUT_MAKEHUMAN(); }
  inline static std::unique_ptr<MakeHumanBody> body_;
};

}  // namespace skinpose::test

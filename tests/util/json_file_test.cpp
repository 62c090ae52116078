#include "skinpose/util/json_file.h"

#include <gtest/gtest.h>

namespace skinpose {
namespace {

TEST(JsonInt, ReadsAsTheLibraryDoesWithinIntsRange) {
  EXPECT_EQ(json_int(nlohmann::json::parse("42")), 42);
  EXPECT_EQ(json_int(nlohmann::json::parse("-2147483648")), -2147483648);
  EXPECT_EQ(json_int(nlohmann::json::parse("2147483647")), 2147483647);
  EXPECT_EQ(json_int(nlohmann::json::parse("2.0")), 2);
  EXPECT_EQ(json_int(nlohmann::json::parse("-3.7")), -3);  // cut, as get<int>() cuts
  EXPECT_EQ(json_ints(nlohmann::json::parse("[1, -1, 0]")), (std::vector<int>{1, -1, 0}));
}

TEST(JsonInt, WhatNoIntHoldsIsTheLibrarysTypeErrorNotUndefinedBehaviour) {
  // 1.9e19 is past every integer type the library has: it reads it as a float (the rig_json
  // fuzzer's finding), and get<int>() would cast it.
  for (const char* text : {"19000000139052983700", "2147483648", "-2147483649", "18446744073709551615", "1e300", "\"7\"", "null", "[1]"}) {
    EXPECT_THROW(json_int(nlohmann::json::parse(text)), nlohmann::json::type_error) << text;
  }
  EXPECT_THROW(json_ints(nlohmann::json::parse("[1, 3e10]")), nlohmann::json::type_error);
  EXPECT_THROW(json_ints(nlohmann::json::parse("{\"a\": 1}")), nlohmann::json::type_error);
}

}  // namespace
}  // namespace skinpose

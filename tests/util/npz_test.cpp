#include "skinpose/util/npz.h"

#include <gtest/gtest.h>

#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

/// A hand-made .npy header: NumPy writes the dict padded so data starts on 64 bytes.
std::string npy(const std::string& descr, bool fortran, const std::string& shape, const std::string& data) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size());
  out += '\x00';
  return out + header + data;
}

TEST(Npy, ReadsIntegerAndBigEndianAndFortranArrays) {
  const std::int32_t ints[3] = {7, -2, 40000};
  const NpyArray a = parse_npy(npy("<i4", false, "(3,)", std::string(reinterpret_cast<const char*>(ints), 12)), "a.npy");
  EXPECT_EQ(a.shape, (std::vector<std::int64_t>{3}));
  EXPECT_EQ(a.values, (std::vector<double>{7, -2, 40000}));

  const std::string big_one("\x3f\xf0\x00\x00\x00\x00\x00\x00", 8);  // 1.0 as big-endian float64
  EXPECT_EQ(parse_npy(npy(">f8", false, "(1,)", big_one), "b.npy").values, (std::vector<double>{1.0}));

  // Fortran order [[1,2,3],[4,5,6]] is stored column by column: 1 4 2 5 3 6.
  const float column_major[6] = {1, 4, 2, 5, 3, 6};
  const NpyArray f = parse_npy(npy("<f4", true, "(2, 3)", std::string(reinterpret_cast<const char*>(column_major), 24)), "f.npy");
  EXPECT_EQ(f.values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(Npy, TruncatedAndUnsupportedAreParseErrors) {
  EXPECT_THROW(parse_npy(npy("<f8", false, "(4,)", std::string(8, '\0')), "short.npy"), ParseError);
  EXPECT_THROW(parse_npy(npy("<c16", false, "(1,)", std::string(16, '\0')), "complex.npy"), ParseError);
  EXPECT_THROW(parse_npy("not numpy", "x.npy"), ParseError);
}

TEST(Npz, RoundTripsArrays) {
  test::ScratchDir dir;
  const std::map<std::string, NpyArray> arrays = {{"matrix", {{2, 2}, {1.5, -2, 3e-9, 4}}}, {"vector", {{3}, {0, 1, 2}}}};
  write_npz(dir.path("a.npz"), arrays);
  const auto back = read_npz(dir.path("a.npz"));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.at("matrix").shape, arrays.at("matrix").shape);
  EXPECT_EQ(back.at("matrix").values, arrays.at("matrix").values);
  EXPECT_EQ(back.at("vector").values, arrays.at("vector").values);
  EXPECT_THROW(read_npz(dir.path("missing.npz")), IoError);
  EXPECT_THROW(read_npz(dir.write("bad.npz", "PK but not really")), ParseError);
}

}  // namespace
}  // namespace skinpose

namespace skinpose {
namespace {

TEST(Npz, AnEntryClaimingMoreBytesThanTheFileHoldsIsRefusedBeforeItIsRead) {
  // Fuzzing found a 540-byte npz whose stored entry claimed 721 MB: it was allocated and
  // zero-filled (seconds) before the read failed. Claims are now checked against the file.
  test::ScratchDir dir;
  write_npz(dir.path("a.npz"), {{"a", {{2}, {1.0, 2.0}}}});
  std::string bytes = read_file_bytes(dir.path("a.npz"));
  const std::size_t central = bytes.find("PK\x01\x02");
  ASSERT_NE(central, std::string::npos);
  for (int i = 0; i < 4; ++i) bytes[central + 24 + static_cast<std::size_t>(i)] = i == 3 ? '\x2a' : '\x00';  // uncompressed size: 704 MB
  try {
    read_npz(dir.write("claims.npz", bytes));
    ADD_FAILURE() << "read";
  } catch (const ParseError& error) {
    EXPECT_NE(std::string(error.what()).find("claims 704643072 bytes"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace skinpose

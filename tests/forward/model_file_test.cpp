#include "skinpose/forward/model_file.h"

#include <gtest/gtest.h>

#include "skinpose/util/npz.h"
#include "skinpose/util/read_file.h"
#include "skinpose/util/zip_archive.h"
#include "skinpose/version.h"
#include "support/test_meshes.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

ModelFile small_model() {
  ModelFile model;
  model.config = test::tiny_network();
  model.metadata = {{"note", "test"}};
  model.parameters.push_back({"a.weight", {{2, 3}, {1.0f, -2.5f, 3.25f, 0.0f, 1e-7f, -1e7f}}});
  model.parameters.push_back({"a.bias", {{2}, {0.5f, -0.5f}}});
  return model;
}

template <typename Expected>
std::string read_error(const std::filesystem::path& path) {
  try {
    read_model_file(path);
  } catch (const Expected& error) {
    return error.what();
  }
  return "(read)";
}

TEST(ModelFile, RoundTripsParametersConfigAndMetadataExactly) {
  test::ScratchDir dir;
  write_model_file(dir.path("m.pt"), small_model());
  const ModelFile read = read_model_file(dir.path("m.pt"));
  EXPECT_EQ(config_to_json(read.config), config_to_json(test::tiny_network()));
  EXPECT_EQ(read.metadata["note"], "test");
  ASSERT_EQ(read.parameters.size(), 2u);
  EXPECT_EQ(read.parameters[0].first, "a.weight");
  EXPECT_EQ(read.parameters[0].second.shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(read.parameters[0].second.values, small_model().parameters[0].second.values);
  EXPECT_EQ(read.parameter("a.bias", "m").values, (std::vector<float>{0.5f, -0.5f}));
  EXPECT_THROW(read.parameter("b.bias", "m"), InvalidInputError);
}

TEST(ModelFile, IsAnNpzArchiveOfFloat32Arrays) {
  test::ScratchDir dir;
  write_model_file(dir.path("m.pt"), small_model());
  const std::map<std::string, std::string> entries = read_zip_entries(dir.path("m.pt"));
  ASSERT_TRUE(entries.contains("skinpose_model.json"));
  ASSERT_TRUE(entries.contains("weights/a.weight.npy"));
  EXPECT_NE(entries.at("weights/a.weight.npy").find("'descr': '<f4'"), std::string::npos);
  const NpyArray weight = parse_npy(entries.at("weights/a.weight.npy"), "a.weight");
  EXPECT_EQ(weight.shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(weight.values[2], 3.25);
}

TEST(ModelFile, AChangedWeightIsAnErrorEvenWithAValidZip) {
  test::ScratchDir dir;
  write_model_file(dir.path("m.pt"), small_model());
  // Rewrite the archive with one weight changed: every zip CRC is right, the fingerprint is not.
  std::map<std::string, std::string> entries = read_zip_entries(dir.path("m.pt"));
  NpyArray bias = parse_npy(entries.at("weights/a.bias.npy"), "bias");
  bias.values[1] = -0.25;
  entries["weights/a.bias.npy"] = encode_npy(bias, NpyType::float32);
  write_zip_entries(dir.path("edited.pt"), {entries.begin(), entries.end()});
  EXPECT_EQ(read_error<ParseError>(dir.path("edited.pt")), dir.path("edited.pt").string() + ": damaged model file: its weights do not match their checksum");
}

TEST(ModelFile, AFlippedBitOrACutIsAOneLineError) {
  test::ScratchDir dir;
  write_model_file(dir.path("m.pt"), small_model());
  std::string bytes = read_file_bytes(dir.path("m.pt"));
  const std::size_t at = bytes.find("weights/a.weight.npy") + 200;  // inside the first array's data
  ASSERT_LT(at, bytes.size());
  std::string flipped = bytes;
  flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
  const std::string message = read_error<ParseError>(dir.write("flipped.pt", flipped));
  EXPECT_EQ(message.rfind(dir.path("flipped.pt").string() + ": ", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(read_error<ParseError>(dir.write("cut.pt", bytes.substr(0, bytes.size() / 2))),
            dir.path("cut.pt").string() + ": not a skinpose model file (truncated or another format)");
  EXPECT_THROW(read_model_file(dir.write("junk.pt", "hello")), ParseError);
  EXPECT_THROW(read_model_file(dir.path("missing.pt")), IoError);
}

TEST(ModelFile, AnotherFormatVersionIsAnError) {
  test::ScratchDir dir;
  write_model_file(dir.path("m.pt"), small_model());
  std::map<std::string, std::string> entries = read_zip_entries(dir.path("m.pt"));
  nlohmann::json header = nlohmann::json::parse(entries.at("skinpose_model.json"));
  header["format_version"] = 4;
  header["skinpose_version"] = "9.0.0";
  entries["skinpose_model.json"] = header.dump();
  write_zip_entries(dir.path("v4.pt"), {entries.begin(), entries.end()});
  EXPECT_EQ(read_error<InvalidInputError>(dir.path("v4.pt")),
            dir.path("v4.pt").string() + ": model format version 4 (written by skinpose 9.0.0), this skinpose " + std::string(kVersion) +
                " reads version 3");
  // A file from before versions were recorded names none.
  header.erase("skinpose_version");
  entries["skinpose_model.json"] = header.dump();
  write_zip_entries(dir.path("old.pt"), {entries.begin(), entries.end()});
  EXPECT_EQ(read_error<InvalidInputError>(dir.path("old.pt")),
            dir.path("old.pt").string() + ": model format version 4, this skinpose " + std::string(kVersion) + " reads version 3");
}

TEST(ModelFile, RecordsTheVersionOfSkinposeThatWroteIt) {
  test::ScratchDir dir;
  ModelFile model = small_model();
  model.written_by = "0.0.1";  // what a file read earlier said; writing records this build
  write_model_file(dir.path("m.pt"), model);
  EXPECT_EQ(read_model_file(dir.path("m.pt")).written_by, std::string(kVersion));
  const nlohmann::json header = nlohmann::json::parse(read_zip_entries(dir.path("m.pt")).at("skinpose_model.json"));
  EXPECT_EQ(header.at("skinpose_version"), std::string(kVersion));
}

TEST(ModelFile, ALibTorchArchiveSaysHowToUpgradeIt) {
  test::ScratchDir dir;
  write_zip_entries(dir.path("old.pt"), {{"old/data.pkl", "pickle"}, {"old/version", "3\n"}});
  const std::string message = read_error<LibTorchModelFileError>(dir.path("old.pt"));
  EXPECT_NE(message.find("model format 1 or 2 (a LibTorch archive)"), std::string::npos) << message;
  EXPECT_NE(message.find("skinpose upgrade-model"), std::string::npos) << message;
}

}  // namespace
}  // namespace skinpose

#include "skinpose/data/pair_dataset.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "skinpose/body/smpl_body.h"
#include "skinpose/io/obj_io.h"
#include "skinpose/mesh/rig.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/synthetic_smpl.h"
#include "support/test_meshes.h"

namespace skinpose {
namespace {

TEST(PairDataset, WritesEveryFileAndTheSameBytesOnAnyThreadCount) {
  test::ScratchDir dir;
  const PairGenerator generator(std::make_shared<SmplBody>(test::write_synthetic_smpl(dir.path("smpl.npz"))));
  PairDatasetOptions options;
  options.pairs = 4;
  options.seed = 11;
  options.show_progress = false;
  options.threads = 1;
  write_pair_dataset(dir.path("one"), generator, options);
  options.threads = 2;
  write_pair_dataset(dir.path("two"), generator, options);

  const std::vector<PairFiles> pairs = read_pair_manifest(dir.path("one"));
  ASSERT_EQ(pairs.size(), 4u);
  EXPECT_EQ(pairs[2].target.filename(), "00002_target.obj");
  for (const auto& entry : std::filesystem::directory_iterator(dir.path("one"))) {
    EXPECT_EQ(read_file_bytes(entry.path()), read_file_bytes(dir.path("two") / entry.path().filename())) << entry.path();
  }
  const Mesh source = read_obj(pairs[1].source);
  const Mesh target = read_obj(pairs[1].target);
  const Rig rig = read_rig(pairs[1].source_rig);
  EXPECT_EQ(source.vertex_count(), test::kSyntheticSmplVertices);
  EXPECT_EQ(target.triangles, source.triangles);
  EXPECT_EQ(rig.vertex_count(), source.vertex_count());
  EXPECT_EQ(rig.joint_count(), 24);

  const nlohmann::json manifest = nlohmann::json::parse(read_file_bytes(dir.path("one/manifest.json")));
  EXPECT_EQ(manifest["seed"], 11);
  EXPECT_EQ(manifest["items"][3]["source_parameters"]["shape"]["betas"].size(), 4u);
  EXPECT_EQ(manifest["items"][3]["reference_parameters"]["pose"].size(), 24u);
}

TEST(PairDataset, ManifestErrorsNameTheFile) {
  test::ScratchDir dir;
  EXPECT_THROW(read_pair_manifest(dir.path("")), IoError);
  dir.write("manifest.json", "{\"format\": \"something-else\"}");
  EXPECT_THROW(read_pair_manifest(dir.path("")), ParseError);
  // Fuzzing found these escaping as the JSON library's own exceptions (docs/reliability.md).
  dir.write("manifest.json", "{\"format\": [\"skinpose-pairs\"], \"protocol\": 7}");
  EXPECT_THROW(read_pair_manifest(dir.path("")), ParseError);
  EXPECT_THROW(read_pair_protocol(dir.path("")), ParseError);
  dir.write("manifest.json", "{\"format\": \"skinpose-pairs\", \"version\": 9999E9999999999}");
  EXPECT_THROW(read_pair_manifest(dir.path("")), ParseError);
  dir.write("manifest.json", "{\"format\": \"skinpose-pairs\", \"version\": \"1\"}");
  EXPECT_THROW(read_pair_manifest(dir.path("")), InvalidInputError);
}

}  // namespace
}  // namespace skinpose

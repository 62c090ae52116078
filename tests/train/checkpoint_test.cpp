#include "skinpose/train/checkpoint.h"

#include <gtest/gtest.h>

#include "skinpose/nn/tensor_fingerprint.h"
#include "skinpose/util/error.h"
#include "skinpose/util/read_file.h"
#include "support/test_meshes.h"
#include "support/tiny_network.h"

namespace skinpose {
namespace {

struct Saved {
  test::ScratchDir dir;
  SkinposeModel model{test::tiny_network()};
  torch::optim::Adam optimizer{model->parameters(), torch::optim::AdamOptions(1e-3)};
  std::filesystem::path path = dir.path("run.pt.ckpt");
  Saved() {
    torch::manual_seed(0);
    save_checkpoint(path, model, optimizer, Checkpoint{1, 250, 0.125});
  }
};

TEST(Checkpoint, RoundTripsThePositionAndTheWeights) {
  const Saved saved;
  SkinposeModel loaded(test::tiny_network());
  const Checkpoint position = load_checkpoint(saved.path, loaded, nullptr, torch::kCPU);
  EXPECT_EQ(position.stage_index, 1);
  EXPECT_EQ(position.step, 250);
  EXPECT_EQ(position.best, 0.125);
  EXPECT_EQ(weights_fingerprint(*loaded), weights_fingerprint(*saved.model));
}

TEST(Checkpoint, DamagedTruncatedOrForeignFilesAreOneLineErrors) {
  const Saved saved;
  SkinposeModel loaded(test::tiny_network());
  std::string bytes = read_file_bytes(saved.path);
  const torch::Tensor weight = saved.model->parameters().front().detach().contiguous();
  const std::size_t at = bytes.find(std::string(static_cast<const char*>(weight.data_ptr()), 16));
  ASSERT_NE(at, std::string::npos);
  std::string flipped = bytes;
  flipped[at + 3] = static_cast<char>(flipped[at + 3] ^ 0x01);
  try {
    load_checkpoint(saved.dir.write("flipped.ckpt", flipped), loaded, nullptr, torch::kCPU);
    ADD_FAILURE() << "a damaged checkpoint loaded";
  } catch (const ParseError& error) {
    EXPECT_EQ(std::string(error.what()), saved.dir.path("flipped.ckpt").string() + ": damaged checkpoint: its weights do not match their checksum");
  }
  EXPECT_THROW(load_checkpoint(saved.dir.write("cut.ckpt", bytes.substr(0, bytes.size() / 2)), loaded, nullptr, torch::kCPU), ParseError);
  NetworkConfig wider = test::tiny_network();
  wider.rig_head_width *= 2;
  SkinposeModel other(wider);
  EXPECT_THROW(load_checkpoint(saved.path, other, nullptr, torch::kCPU), InvalidInputError);
}

}  // namespace
}  // namespace skinpose

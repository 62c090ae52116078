// A rank other than 0 of the distributed tests' runs (distributed_run.h), as its own process.
// Arguments: SMPL OUT WORLD_SIZE RANK INIT_METHOD LR_SCALE STOP_AFTER [die]. With "die", the
// process ends abruptly after STOP_AFTER steps, as a killed rank would: no goodbye to the others.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <ATen/Parallel.h>

#include "distributed_run.h"
#include "skinpose/util/error.h"

int main(int argc, char** argv) {
  if (argc < 8) {
    std::fprintf(stderr, "usage: %s SMPL OUT WORLD_SIZE RANK INIT_METHOD LR_SCALE STOP_AFTER [die]\n", argv[0]);
    return 2;
  }
  at::set_num_threads(1);
  skinpose::test::DistributedRun run;
  run.smpl = argv[1];
  run.out = argv[2];
  run.world_size = std::stoi(argv[3]);
  run.rank = std::stoi(argv[4]);
  run.init_method = argv[5];
  run.learning_rate_scale = std::stod(argv[6]);
  run.stop_after = std::stoll(argv[7]);
  const bool die = argc > 8 && std::string(argv[8]) == "die";
  try {
    skinpose::test::train_rank(run);
  } catch (const skinpose::Error& error) {
    std::fprintf(stderr, "worker: %s\n", error.what());
    return 1;
  }
  if (die) std::_Exit(0);
  return 0;
}

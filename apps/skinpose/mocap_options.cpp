#include "mocap_options.h"

namespace skinpose::cli {

CLI::Option* add_mocap_options(CLI::App* command, MocapSettings& settings) {
  command->add_option("--mocap", settings.folder, "the motion-capture folder (default: $SKINPOSE_MOCAP, else ../shared/data/mocap)");
  return command->add_option("--mocap-poses", settings.probability,
                             "probability of a pose from motion capture (BVH clips on CC_Base's skeleton; the native protocol takes the held-out tuning clips)")
      ->check(CLI::Range(0.0, 1.0));
}

}  // namespace skinpose::cli

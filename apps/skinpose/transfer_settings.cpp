#include "transfer_settings.h"

#include <fmt/format.h>

#include "skinpose/util/error.h"

namespace skinpose::cli {

void add_transfer_settings(CLI::App* command, PoseTransferOptions& settings) {
  command->add_option("--residual-smoothing", settings.residual_smoothing,
                      "smoothing sweeps of the network's correction over skeleton LBS (0: the network's output as is)")
      ->check(CLI::Range(0, 10000));
  command->add_option("--weight-diffusion", settings.weight_diffusion,
                      "λ of the implicit diffusion of the source's predicted weights before they skin it (0: as predicted)")
      ->check(CLI::Range(0.0f, 1e4f));
  command->add_flag("!--no-tear-repair", settings.repair_tears,
                    "leave the result as skinning posed it where it tore the surface (edges over 2x their rest length), not mended as-rigid-as-possible");
  command->add_flag("!--no-file-skeleton", settings.file_skeletons,
                    "rig every mesh by the network, also one whose file's skeleton names a person's limbs (by default such a skeleton rigs its mesh)");
  PoseFitOptions& fit = settings.fit;
  command->add_option("--fit-iterations", fit.iterations, "Gauss-Newton steps of test-time pose fitting, used where it explains the reference (0: off)")
      ->check(CLI::Range(0, 1000));
  command->add_flag("!--no-fit-rolls", fit.also_rolled,
                    "four-legged models: rig the meshes only as they lie, not also rolled a quarter turn each way to stand (about 3x faster)");
  command->add_flag("!--no-fit-turns", fit.also_turned,
                    "people: rig the meshes only as read, not also turned to face the networks' front and turned round, the fit choosing the reading");
  command->add_option("--fit-reading-margin", fit.reading_margin,
                      "people: another reading is kept where its fit ends below this share of the kept one's distance")
      ->check(CLI::Range(0.0f, 2.0f));
  command->add_option("--fit-reading-accept", fit.reading_accept, "people: meters; another reading is kept only where its fit ends nearer than this")
      ->check(CLI::Range(0.0f, 10.0f));
  command->add_option("--fit-settled", fit.settled_distance,
                      "people: meters; a fit of the meshes as read that ends nearer than this tries no other reading")
      ->check(CLI::Range(0.0f, 10.0f));
  command->add_flag("!--no-fit-from-rest", fit.also_from_rest, "fit from the networks' start only, not also from the unposed source");
  // The fit's weights, for tuning them on tuning pairs (pose_fitting.h has their meaning).
  command->add_option("--fit-prior", fit.prior_weight, "weight of the fit's prior")->check(CLI::Range(0.0f, 1e6f));
  command->add_option("--fit-bones", fit.bone_weight, "weight of the fit's bone directions")->check(CLI::Range(0.0f, 1e6f));
  command->add_option("--fit-robust-scale", fit.robust_scale, "Geman-McClure scale of the fit's surface term (meters)")->check(CLI::Range(1e-4f, 10.0f));
  command->add_option("--fit-wide-scale", fit.wide_scale, "how many times the robust scale is wider for the fit's first half of steps (1: never)")
      ->check(CLI::Range(1.0f, 100.0f));
  CLI::Option* accept =
      command->add_option("--fit-accept", fit.accept_distance, "mean distance (meters) under which the fit's result is used")->check(CLI::Range(0.0f, 10.0f));
  CLI::Option* abandon = command->add_option("--fit-abandon", fit.abandon_distance,
                                             "mean distance (meters) past which a fit stops after two steps (default: --fit-accept's)")
                             ->check(CLI::Range(0.0f, 10.0f));
  command->parse_complete_callback([&fit, accept, abandon] {
    // A fit stopped early must be one that would not be accepted (pose_fitting.h).
    if (accept->count() > 0 && abandon->count() == 0) fit.abandon_distance = fit.accept_distance;
    if (fit.abandon_distance < fit.accept_distance) {
      throw InvalidInputError(fmt::format("--fit-abandon {} is below --fit-accept {}", fit.abandon_distance, fit.accept_distance));
    }
  });
}

}  // namespace skinpose::cli

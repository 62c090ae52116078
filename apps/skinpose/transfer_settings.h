#pragma once
/// \file transfer_settings.h
/// The flags of every setting a transfer takes (PoseTransferOptions, less its frames and
/// names), registered once for transfer, eval and serve alike. A new setting is its field in
/// PoseTransferOptions (or PoseFitOptions), its flag here, and its keyword in the Python
/// module's transfer_keyword (docs/layout.md).

#include <CLI/CLI.hpp>

#include "skinpose/infer/pose_transfer.h"

namespace skinpose::cli {

/// Registers the flags on `command`, writing into `settings` (which must outlive parsing);
/// after parsing, checks them together (a fit stopped early must be one that would not be
/// accepted) and throws InvalidInputError naming the flags that disagree.
void add_transfer_settings(CLI::App* command, PoseTransferOptions& settings);

}  // namespace skinpose::cli

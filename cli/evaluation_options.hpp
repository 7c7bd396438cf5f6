#pragma once
// The evaluation options shared by the commands that evaluate (eval, tune): protocol,
// similarity, zero distance and height rule, registered and resolved into EvalSettings in one
// place so that every command spells and checks them alike.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/eval/protocol.hpp"

namespace motbench::cli {

struct EvaluationOptions {
  std::string protocol;  // empty: the caller's default (the dataset's)
  std::string similarity;
  std::optional<double> zero_distance, min_height;
  std::string samota_dimension;      // empty: 3d
  std::optional<double> samota_iou;  // empty: the dimension's default
};

// --protocol, --sim (alias --similarity), --d0 (alias --zero-distance), --min-height,
// --samota-dim, --samota-iou.
void add_evaluation_options(CLI::App& cmd, EvaluationOptions& options);

// The protocol's defaults with the options applied; `default_protocol` is used when --protocol
// is not given. Throws UsageError for an unknown protocol, similarity or sAMOTA dimension, a
// d0 <= 0 or an sAMOTA IoU outside (0, 1].
EvalSettings evaluation_settings(const EvaluationOptions& options,
                                 const std::string& default_protocol);

}  // namespace motbench::cli

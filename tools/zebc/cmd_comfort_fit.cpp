// `zebc comfort-fit DATA_DIR -o FILE`: fits the comfort model on the CC_Base
// motion-capture takes of DATA_DIR (e.g. ../shared/data/mocap/cmu-iclone) and
// writes it (atomically) as a comfort file. Deterministic: the same data and
// zebc give the same bytes.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "backend/comfort/comfort_json.h"
#include "backend/emit/output_files.h"
#include "backend/comfort/fit_takes.h"
#include "backend/skeleton/load.h"
#include "frontend/source/data_error.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

int run_comfort_fit(std::span<const std::string> args) {
  ArgParser parser("comfort-fit", "comfort-fit DATA_DIR -o FILE [--stdlib DIR]");
  std::vector<std::string> inputs;
  std::string output, stdlib;
  bool quiet = false;
  parser.positionals(&inputs, "DATA_DIR", 1, "folder of CC_Base .bvh takes");
  parser.option("--output", &output, "FILE", "the comfort file to write (e.g. stdlib/comfort.json)");
  parser.alias("-o", "--output");
  parser.option("--stdlib", &stdlib, "DIR", "standard library folder (its skeleton.json is the target skeleton)");
  parser.flag("--quiet", &quiet, "print nothing on success");
  if (auto code = parser.parse(args)) return *code;
  if (inputs.size() != 1) {
    std::cerr << "zebc comfort-fit: error: expected one DATA_DIR\n";
    return kExitUsage;
  }
  if (output.empty()) {
    std::cerr << "zebc comfort-fit: error: missing `-o FILE`\n";
    return kExitUsage;
  }
  const std::filesystem::path skeleton_file = skeleton::skeleton_path(resolve_stdlib(stdlib));
  std::optional<skeleton::Model> model;
  try {
    model = skeleton::load_model(skeleton_file);
  } catch (const DataError& e) {
    std::cerr << fmt::format("{}: error: {}\n", skeleton_file.string(), e.what());
    return kExitInputErrors;
  }
  comfort::FitReport report;
  try {
    report = comfort::fit_comfort_model(*model, inputs[0], fmt::format("zebc comfort-fit {}", ZEBC_VERSION));
  } catch (const DataError& e) {
    std::cerr << e.what() << "\n";
    return kExitInputErrors;
  }
  if (auto err = emit::write_outputs({{output, comfort::write_comfort_json(report.model)}})) {
    std::cerr << fmt::format("zebc comfort-fit: error: {}\n", *err);
    return kExitUsage;
  }
  if (!quiet) {
    const auto& s = report.stats;
    std::cout << fmt::format(
        "{}: {} DOFs from {} frames of {} takes (calibration: {}); {} frames with an unconverged fit, "
        "elbow off-hinge residual mean {:.2f} deg, max {:.2f} deg; elbow hinge correction {:.2f} / {:.2f} deg\n",
        output, report.model.dofs.size(), report.model.provenance.frames, report.model.provenance.takes.size(),
        report.model.provenance.calibration, s.unconverged, s.frames ? s.elbow_residual_sum / (2.0 * static_cast<double>(s.frames)) : 0.0,
        s.max_elbow_residual, report.hinge_correction_deg[0], report.hinge_correction_deg[1]);
  }
  return kExitOk;
}

const CommandRegistration kRegistration("comfort-fit", "fit the comfort model on motion-capture takes",
                                        run_comfort_fit);

}  // namespace
}  // namespace zebc::driver

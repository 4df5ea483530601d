// `zebc comfort-plot FILE -o DIR`: one SVG per joint group of a comfort model
// (belly, waist, thorax, clavicle, shoulder, elbow), like the thesis'
// figures 30-35. Each file is written atomically.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "backend/comfort/comfort_json.h"
#include "backend/emit/output_files.h"
#include "backend/comfort/plot_svg.h"
#include "tools/zebc/args.h"
#include "tools/zebc/command.h"

namespace zebc::driver {
namespace {

int run_comfort_plot(std::span<const std::string> args) {
  ArgParser parser("comfort-plot", "comfort-plot FILE -o DIR [--stdlib DIR]");
  std::vector<std::string> inputs;
  std::string output, stdlib;
  parser.positionals(&inputs, "FILE", 1, "a comfort model (e.g. stdlib/comfort.json)");
  parser.option("--output", &output, "DIR", "folder for the SVG files (created if missing)");
  parser.alias("-o", "--output");
  parser.option("--stdlib", &stdlib, "DIR", "standard library folder (unused by this command)");
  if (auto code = parser.parse(args)) return *code;
  if (inputs.size() != 1) {
    std::cerr << "zebc comfort-plot: error: expected one FILE\n";
    return kExitUsage;
  }
  if (output.empty()) {
    std::cerr << "zebc comfort-plot: error: missing `-o DIR`\n";
    return kExitUsage;
  }
  std::ifstream in(inputs[0], std::ios::binary);
  if (!in) {
    std::cerr << fmt::format("zebc comfort-plot: error: cannot open `{}`\n", inputs[0]);
    return kExitUsage;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::optional<comfort::ComfortModel> model;
  try {
    model = comfort::read_comfort_json(text.str());
  } catch (const DataError& e) {
    std::cerr << fmt::format("{}: error: {}\n", inputs[0], e.what());
    return kExitInputErrors;
  }
  std::error_code ec;
  std::filesystem::create_directories(output, ec);
  if (ec || !std::filesystem::is_directory(output)) {
    std::cerr << fmt::format("zebc comfort-plot: error: cannot create folder `{}`\n", output);
    return kExitUsage;
  }
  std::vector<emit::OutputFile> files;
  for (const auto& group : comfort::plot_groups(*model))
    files.push_back({std::filesystem::path(output) / ("comfort_" + group.name + ".svg"),
                     comfort::group_svg(group, model->provenance)});
  if (auto err = emit::write_outputs(files)) {  // every figure or none
    std::cerr << fmt::format("zebc comfort-plot: error: {}\n", *err);
    return kExitUsage;
  }
  for (const emit::OutputFile& f : files) std::cout << f.path.string() << "\n";
  return kExitOk;
}

const CommandRegistration kRegistration("comfort-plot", "plot a comfort model as SVG figures",
                                        run_comfort_plot);

}  // namespace
}  // namespace zebc::driver

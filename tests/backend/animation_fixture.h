// Shared by the animation and BVH tests: every example of examples/*.zbd
// lowered, solved (default solver parameters, neutral comfort) and animated
// with the default options, once per test run.
#pragma once

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend/animation/animation.h"
#include "backend/compile/solve_module.h"
#include "frontend/diagnostics/engine.h"
#include "frontend/source/source_manager.h"
#include "ir/passes/passes.h"
#include "ir/sema/lower.h"
#include "skeleton_fixture.h"

namespace zebc::testing {

struct AnimatedSign {
  std::string file;  // the example's stem: "immeuble"
  ir::Sign sign;
  compile::SolvedSign solved;
  animation::Animation animation;
};

// The .zbd files directly in `folder` (relative to the source tree), sorted.
inline std::vector<std::filesystem::path> sign_files(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(ZEBC_SOURCE_DIR) + "/" + folder)) {
    if (e.path().extension() == ".zbd") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

inline std::vector<std::filesystem::path> example_files() { return sign_files("examples"); }

// Every sign of those files lowered, solved and animated.
inline std::vector<AnimatedSign> animate_files(const std::vector<std::filesystem::path>& files) {
  const skeleton::Model& model = stdlib_skeleton();
  std::vector<AnimatedSign> out;
  for (const auto& path : files) {
    SourceManager sources;
    diag::DiagnosticEngine diags(sources);
    sema::LowerOptions options;
    options.stdlib_dir = std::string(ZEBC_SOURCE_DIR) + "/stdlib";
    auto module = sema::lower_file(path.string(), options, sources, diags);
    if (!module) throw std::runtime_error("cannot load " + path.string());
    ir::run_passes(*module);
    if (module->signs.empty()) throw std::runtime_error("no sign in " + path.string());
    const compile::SolvedModule solved = compile::solve_module(model, *module, solver::SolverParams{});
    for (const compile::SolvedSign& s : solved.signs) {
      AnimatedSign a;
      a.file = path.stem().string();
      a.sign = module->signs[s.sign];
      a.solved = s;
      a.animation = animation::animate(model, a.sign, a.solved);
      out.push_back(std::move(a));
    }
  }
  return out;
}

inline const std::vector<AnimatedSign>& animated_examples() {
  static const std::vector<AnimatedSign> all = animate_files(example_files());
  return all;
}

}  // namespace zebc::testing

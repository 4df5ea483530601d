// The models a compilation needs from the standard library folder: the
// skeleton (stdlib/skeleton.json) and the comfort model (stdlib/comfort.json).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "backend/comfort/comfort_model.h"
#include "backend/skeleton/model.h"

namespace zebc::compile {

struct StdlibModels {
  std::optional<skeleton::Model> skeleton;
  std::optional<comfort::ComfortModel> comfort;
  std::string error;  // set when either failed: names the file and what is wrong
};

StdlibModels load_stdlib_models(const std::filesystem::path& stdlib_dir);

}  // namespace zebc::compile

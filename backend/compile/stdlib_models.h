// The models a compilation needs from the standard library folder: the
// skeleton (stdlib/skeleton.json) and the comfort model (stdlib/comfort.json).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "backend/comfort/comfort_model.h"
#include "backend/skeleton/model.h"
#include "frontend/source/data_error.h"

namespace zebc::compile {

struct StdlibModels {
  skeleton::Model skeleton;
  comfort::ComfortModel comfort;
};

// Both models, or DataError naming the file and what is wrong with it.
StdlibModels load_stdlib_models(const std::filesystem::path& stdlib_dir);

}  // namespace zebc::compile

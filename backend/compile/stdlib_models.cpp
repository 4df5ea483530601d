#include "backend/compile/stdlib_models.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "backend/comfort/comfort_json.h"
#include "backend/skeleton/load.h"

namespace zebc::compile {

StdlibModels load_stdlib_models(const std::filesystem::path& stdlib_dir) {
  StdlibModels out;
  const std::filesystem::path skeleton_path = stdlib_dir / "skeleton.json";
  try {
    out.skeleton = skeleton::load_model(skeleton_path);
  } catch (const std::exception& e) {
    out.error = fmt::format("cannot load the skeleton `{}`: {}", skeleton_path.generic_string(), e.what());
    return out;
  }
  const std::filesystem::path comfort_path = stdlib_dir / "comfort.json";
  std::ifstream in(comfort_path, std::ios::binary);
  if (!in) {
    out.error = fmt::format("cannot read the comfort model `{}`", comfort_path.generic_string());
    return out;
  }
  std::ostringstream text;
  text << in.rdbuf();
  comfort::ComfortReadResult read = comfort::read_comfort_json(text.str());
  if (!read.model) {
    out.error = fmt::format("invalid comfort model `{}`: {}", comfort_path.generic_string(), read.error);
    return out;
  }
  out.comfort = std::move(read.model);
  return out;
}

}  // namespace zebc::compile

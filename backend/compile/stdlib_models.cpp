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
  } catch (const DataError& e) {
    throw DataError(e.entry(), fmt::format("cannot load the skeleton `{}`: {}", skeleton_path.generic_string(), e.what()));
  }
  const std::filesystem::path comfort_path = stdlib_dir / "comfort.json";
  std::ifstream in(comfort_path, std::ios::binary);
  if (!in) throw DataError("", fmt::format("cannot read the comfort model `{}`", comfort_path.generic_string()));
  std::ostringstream text;
  text << in.rdbuf();
  try {
    out.comfort = comfort::read_comfort_json(text.str());
  } catch (const DataError& e) {
    throw DataError(e.entry(), fmt::format("invalid comfort model `{}`: {}", comfort_path.generic_string(), e.what()));
  }
  return out;
}

}  // namespace zebc::compile

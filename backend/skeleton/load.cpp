#include "backend/skeleton/load.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "backend/skeleton/load_steps.h"
#include "frontend/source/data_error.h"

namespace zebc::skeleton {

namespace {
Model load(std::string_view json_text, const std::string& source) {
  const json_reader::Json doc = json_reader::parse_strict(json_text, source);
  json_reader::require_object(doc, source, "", "the skeleton file");
  json_reader::Reader top(doc, source, "", "the skeleton file");
  if (top.string("format") != "zebc-skeleton") top.fail("field `format` must be \"zebc-skeleton\"");
  if (top.integer("version") != 1) top.fail("unsupported `version` (this zebc reads version 1)");

  Model model;  // filled step by step; only returned once every step passed
  model.name = top.string("name");
  json_reader::require_object(top.get("unit"), source, "unit", "`unit`");
  json_reader::Reader unit(top.get("unit"), source, "unit", "`unit`");
  model.unit_cm = unit.number("centimetres");
  if (!(model.unit_cm > 0)) unit.fail("`centimetres` must be positive");

  load_steps::read_blocks(doc, source, model);
  load_steps::read_vocabulary(doc, source, model);
  load_steps::read_dependencies(doc, source, model);
  return model;
}
}  // namespace

Model load_model_from_string(std::string_view json_text, std::string_view source_view) {
  const std::string source(source_view);
  try {
    return load(json_text, source);
  } catch (const nlohmann::json::exception& e) {
    // The readers check types before every access; this is the safety net.
    throw DataError("", fmt::format("{}: malformed skeleton file: {}", source, e.what()));
  }
}

std::filesystem::path skeleton_path(const std::filesystem::path& stdlib_dir) {
  return stdlib_dir / "skeleton.json";
}

Model load_model(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError("", fmt::format("{}: cannot open the skeleton file", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DataError("", fmt::format("{}: cannot read the skeleton file", path.string()));
  return load_model_from_string(text.str(), path.string());
}

}  // namespace zebc::skeleton

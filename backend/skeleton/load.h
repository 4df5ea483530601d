// Loading a skeleton file: parse, validate, run Algorithme 2 and build the
// flat model. Every malformed or inconsistent input (bad JSON, unknown
// parent, a containment cycle, a non-terminal block with no entry or exit, a
// DOF with min > max, a site on an unknown bone, a duplicate name...) throws
// DataError naming the entry; nothing is returned half-built.
#pragma once

#include <filesystem>
#include <string_view>

#include "backend/skeleton/model.h"

namespace zebc::skeleton {

// `source` names the text in messages (a path, or "<string>").
Model load_model_from_string(std::string_view json_text, std::string_view source = "<string>");
Model load_model(const std::filesystem::path& path);

// The skeleton file of a standard library folder: DIR/skeleton.json.
std::filesystem::path skeleton_path(const std::filesystem::path& stdlib_dir);

}  // namespace zebc::skeleton

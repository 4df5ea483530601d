// The steps of loading a skeleton file, in order; each validates what it
// reads and throws DataError naming the entry. Internal to load.cpp and
// its siblings.
#pragma once

#include <string>

#include "backend/skeleton/json_reader.h"
#include "backend/skeleton/model.h"

namespace zebc::skeleton::load_steps {

using json_reader::Json;

// "blocks": the hierarchy (parents, entries/exits, connections), Algorithme 2,
// then each bone's offset, rest frame, length and DOFs.
void read_blocks(const Json& doc, const std::string& source, Model& model);
// "vocabulary": the language's sites and bone vectors.
void read_vocabulary(const Json& doc, const std::string& source, Model& model);
// "dynamic_ranges", "distributions", "thumb_cmc", and the per-DOF indices.
void read_dependencies(const Json& doc, const std::string& source, Model& model);

}  // namespace zebc::skeleton::load_steps

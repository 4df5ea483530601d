// `stdlib/comfort.json`: writing (deterministic bytes: keys sorted, every
// real number with 6 decimals, numeric arrays wrapped 10 to a line) and
// reading back with validation.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "backend/comfort/comfort_model.h"
#include "frontend/source/data_error.h"

namespace zebc::comfort {

inline constexpr int kComfortFormatVersion = 1;

std::string write_comfort_json(const ComfortModel& model);

// The model, or DataError saying what is wrong ("invalid JSON: ...",
// "dof `x` appears twice", "provenance: missing `frames`").
ComfortModel read_comfort_json(std::string_view text);

}  // namespace zebc::comfort

// What every emitter reads: the skeleton, the IR module, its solution and
// the sources the ranges point into. Borrowed references; nothing is copied.
#pragma once

#include "backend/compile/solve_module.h"
#include "backend/skeleton/model.h"
#include "frontend/source/source_manager.h"
#include "ir/ir.h"

namespace zebc::emit {

struct Compilation {
  const skeleton::Model& model;
  const ir::Module& module;
  const compile::SolvedModule& solved;  // solved.signs[i] is module.signs[solved.signs[i].sign]
  const SourceManager& sources;
};

}  // namespace zebc::emit

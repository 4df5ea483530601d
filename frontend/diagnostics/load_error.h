// The diagnostic of a file that could not be loaded, whoever tried to load it.
#pragma once

#include "frontend/diagnostics/diagnostic.h"
#include "frontend/source/source_manager.h"

namespace zebc::diag {

// Z0001, Z0002 or Z0003 by the kind of failure, with the system's reason.
Diagnostic cannot_read(const LoadError& error);

}  // namespace zebc::diag

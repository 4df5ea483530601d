// `zebc view --watch`: a small HTTP server on this machine (cpp-httplib,
// from Debian) that serves the viewer's page and recompiles the file when
// it, or a file it USEs, is saved. The page polls `GET /state` and fetches
// `GET /data.json` when the generation changes (docs/viewer.md, "Watch").
// An error in the file keeps the last good signer and sends the
// diagnostics. Ctrl-C (SIGINT) or SIGTERM stops it cleanly.
#pragma once

#include <string>

#include "tools/zebc/compile_run.h"

namespace zebc::driver {

// Serves until stopped; the exit code (0, or 2 when the viewer's files are
// missing or the address cannot be bound).
int serve_watch(const std::string& file, const std::string& host, const std::string& port,
                const CompileSettings& settings);

}  // namespace zebc::driver

// `zebc lsp`'s connection: the protocol over stdin and stdout. A reader
// thread takes frames off stdin (lsp_transport.h) and queues them, noting
// each `$/cancelRequest` as it arrives so that a request still queued is
// answered as cancelled; the calling thread hands them to the server in
// order. stdout is kept for the protocol alone: the descriptor is
// duplicated for the writer and fd 1 pointed at stderr, so a stray print
// anywhere (a library's) lands in the log, never in the stream.
#pragma once

#include "backend/pipeline/toolchain.h"
#include "tools/zebc/lsp_server.h"

namespace zebc::lsp {

// Serves until `exit` or the end of the input; the exit code (0 after
// `shutdown`, else 1; 2 when stdout cannot be set up).
int serve_stdio(const pipeline::Toolchain& toolchain, const ServerOptions& options);

}  // namespace zebc::lsp

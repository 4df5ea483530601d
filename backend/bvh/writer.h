// The BVH writer: `Bvh` -> text, the inverse of the reader. Joints are
// written nested in tree order (children in the order they appear in
// `Bvh::joints`), a leaf gets its `End Site` (a zero offset if it has none),
// and every frame row lists the channels in the order the joints are written.
// Numbers use a fixed number of decimals, so the same document always gives
// the same bytes; `-0` is written `0`.
#pragma once

#include <string>

#include "backend/bvh/bvh.h"

namespace zebc::bvh {

struct WriteOptions {
  int decimals = 9;             // offsets, positions and angles
  int frame_time_decimals = 10; // `Frame Time`: >= 7 significant digits down to 1 ms
};

// Throws std::invalid_argument on a document the format cannot hold (no
// joint, a joint name with white space or braces, a parent after its child,
// values not frame_count * channel_count).
std::string write_bvh_text(const Bvh& doc, const WriteOptions& options = {});

}  // namespace zebc::bvh

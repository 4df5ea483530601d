// A short, stable content hash (FNV-1a, 64 bits) naming a file's exact bytes,
// e.g. which skeleton.json a JSON output was computed with. Not cryptographic:
// it tells versions apart, it does not authenticate them.
#pragma once

#include <string>
#include <string_view>

namespace zebc::emit {

// "fnv1a64:" followed by 16 lowercase hexadecimal digits.
std::string content_hash(std::string_view bytes);

}  // namespace zebc::emit

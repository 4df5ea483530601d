#include "backend/emit/content_hash.h"

#include <cstdint>

#include <fmt/format.h>

namespace zebc::emit {

std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

}  // namespace zebc::emit

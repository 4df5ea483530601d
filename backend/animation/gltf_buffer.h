// The binary side of a glTF 2.0 document: one buffer that arrays of floats
// and integers are appended to, each as its own buffer view (4-byte aligned,
// as every accessor component here is at most 4 bytes) with one accessor
// over it, written into the document's `bufferViews` and `accessors`.
// Little-endian, as glTF requires (the host's order: x86 and ARM Linux).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace zebc::animation {

// glTF's componentType and bufferView target codes.
enum class Component : int { unsigned_byte = 5121, unsigned_short = 5123, unsigned_int = 5125, float32 = 5126 };
enum class ViewTarget : int { none = 0, vertices = 34962, indices = 34963 };

class GltfBuffer {
 public:
  explicit GltfBuffer(nlohmann::json& document) : doc_(document) {}

  // Appends `values` (count * width numbers: `type` is "SCALAR", "VEC3",
  // "VEC4" or "MAT4") and returns the new accessor's index. With `bounds`,
  // the accessor carries per-component min and max (glTF requires them on
  // POSITION and on animation inputs).
  int floats(const std::vector<float>& values, const char* type, ViewTarget target, bool bounds = false);
  int bytes(const std::vector<std::uint8_t>& values, const char* type, ViewTarget target);
  int shorts(const std::vector<std::uint16_t>& values, const char* type, ViewTarget target);

  const std::string& data() const { return data_; }

 private:
  int append(const void* bytes, std::size_t size, Component component, std::size_t count, const char* type,
             ViewTarget target);
  nlohmann::json& doc_;
  std::string data_;
};

// How many numbers one element of an accessor type holds ("VEC3": 3).
int type_width(std::string_view type);

// RFC 4648 base64, for a buffer embedded as a data: URI.
std::string base64(std::string_view bytes);

}  // namespace zebc::animation

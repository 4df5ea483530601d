#include "backend/animation/gltf_buffer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace zebc::animation {

int type_width(std::string_view type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT4") return 16;
  throw std::invalid_argument("glTF: unknown accessor type");
}

int GltfBuffer::append(const void* bytes, std::size_t size, Component component, std::size_t count, const char* type,
                       ViewTarget target) {
  while (data_.size() % 4 != 0) data_.push_back('\0');
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", data_.size()}, {"byteLength", size}};
  if (target != ViewTarget::none) view["target"] = static_cast<int>(target);
  data_.append(static_cast<const char*>(bytes), size);
  doc_["bufferViews"].push_back(std::move(view));
  const int view_index = static_cast<int>(doc_["bufferViews"].size()) - 1;
  doc_["accessors"].push_back(
      {{"bufferView", view_index}, {"componentType", static_cast<int>(component)}, {"count", count}, {"type", type}});
  return static_cast<int>(doc_["accessors"].size()) - 1;
}

int GltfBuffer::floats(const std::vector<float>& values, const char* type, ViewTarget target, bool bounds) {
  const auto width = static_cast<std::size_t>(type_width(type));
  if (values.empty() || values.size() % width != 0) throw std::invalid_argument("glTF: an accessor's values do not fill its elements");
  const int accessor = append(values.data(), values.size() * sizeof(float), Component::float32, values.size() / width, type, target);
  if (bounds) {
    std::vector<float> lo(width, std::numeric_limits<float>::max()), hi(width, std::numeric_limits<float>::lowest());
    for (std::size_t i = 0; i < values.size(); ++i) {
      lo[i % width] = std::min(lo[i % width], values[i]);
      hi[i % width] = std::max(hi[i % width], values[i]);
    }
    doc_["accessors"][static_cast<std::size_t>(accessor)]["min"] = lo;
    doc_["accessors"][static_cast<std::size_t>(accessor)]["max"] = hi;
  }
  return accessor;
}

// As a vertex attribute an element must fill a multiple of 4 bytes (glTF
// 3.6.2.4): the joints' VEC4 of bytes does, tightly packed.
int GltfBuffer::bytes(const std::vector<std::uint8_t>& values, const char* type, ViewTarget target) {
  const auto width = static_cast<std::size_t>(type_width(type));
  if (values.empty() || values.size() % width != 0) throw std::invalid_argument("glTF: an accessor's values do not fill its elements");
  return append(values.data(), values.size(), Component::unsigned_byte, values.size() / width, type, target);
}

int GltfBuffer::shorts(const std::vector<std::uint16_t>& values, const char* type, ViewTarget target) {
  const auto width = static_cast<std::size_t>(type_width(type));
  if (values.empty() || values.size() % width != 0) throw std::invalid_argument("glTF: an accessor's values do not fill its elements");
  return append(values.data(), values.size() * sizeof(std::uint16_t), Component::unsigned_short, values.size() / width, type,
                target);
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

}  // namespace zebc::animation

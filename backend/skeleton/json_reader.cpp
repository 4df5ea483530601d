#include "backend/skeleton/json_reader.h"

#include <cmath>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "frontend/source/data_error.h"

namespace zebc::skeleton::json_reader {

Json parse_strict(std::string_view text, const std::string& source) {
  // A stack of the keys seen in each open object: nlohmann keeps the last of
  // two equal keys silently, which would hide a duplicate site or bone name.
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  auto callback = [&](int /*depth*/, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start: keys.emplace_back(); break;
      case Json::parse_event_t::object_end:
        if (!keys.empty()) keys.pop_back();
        break;
      case Json::parse_event_t::key:
        if (!keys.empty() && !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
          duplicate = parsed.get<std::string>();
        }
        break;
      default: break;
    }
    return true;
  };
  Json doc;
  try {
    doc = Json::parse(text.begin(), text.end(), callback);
  } catch (const Json::exception& e) {
    throw DataError("", fmt::format("{}: invalid JSON: {}", source, e.what()));
  }
  if (!duplicate.empty()) {
    throw DataError(duplicate, fmt::format("{}: duplicate name `{}` (a key repeated in one JSON object)",
                                               source, duplicate));
  }
  return doc;
}

Reader::Reader(const Json& object, std::string source, std::string entry_name, std::string what)
    : object_(object), source_(std::move(source)), entry_name_(std::move(entry_name)), what_(std::move(what)) {}

void Reader::fail(const std::string& message) const {
  throw DataError(entry_name_, fmt::format("{}: {}: {}", source_, what_, message));
}

bool Reader::has(const char* key) const { return object_.contains(key) && !object_.at(key).is_null(); }

const Json& Reader::get(const char* key) const {
  if (!object_.contains(key)) fail(fmt::format("missing field `{}`", key));
  return object_.at(key);
}

std::string Reader::string(const char* key) const {
  const Json& v = get(key);
  if (!v.is_string()) fail(fmt::format("field `{}` must be a string", key));
  return v.get<std::string>();
}

std::string Reader::string_or(const char* key, std::string fallback) const {
  return has(key) ? string(key) : fallback;
}

double Reader::number(const char* key) const {
  const Json& v = get(key);
  if (!v.is_number()) fail(fmt::format("field `{}` must be a number", key));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(fmt::format("field `{}` must be finite", key));
  return d;
}

double Reader::number_or(const char* key, double fallback) const { return has(key) ? number(key) : fallback; }

int Reader::integer(const char* key) const {
  const Json& v = get(key);
  if (!v.is_number_integer()) fail(fmt::format("field `{}` must be an integer", key));
  return v.get<int>();
}

bool Reader::boolean_or(const char* key, bool fallback) const {
  if (!has(key)) return fallback;
  const Json& v = get(key);
  if (!v.is_boolean()) fail(fmt::format("field `{}` must be true or false", key));
  return v.get<bool>();
}

Eigen::Vector3d to_vector3(const Json& v, const Reader& context, const char* key) {
  if (!v.is_array() || v.size() != 3) context.fail(fmt::format("field `{}` must be an array of 3 numbers", key));
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[static_cast<std::size_t>(i)].is_number()) {
      context.fail(fmt::format("field `{}` must be an array of 3 numbers", key));
    }
    out[i] = v[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(out[i])) context.fail(fmt::format("field `{}` must be finite", key));
  }
  return out;
}

Eigen::Vector3d Reader::vector3(const char* key) const { return to_vector3(get(key), *this, key); }

const Json& Reader::array(const char* key) const {
  const Json& v = get(key);
  if (!v.is_array()) fail(fmt::format("field `{}` must be an array", key));
  return v;
}

const Json& Reader::object(const char* key) const {
  const Json& v = get(key);
  if (!v.is_object()) fail(fmt::format("field `{}` must be an object", key));
  return v;
}

void require_object(const Json& value, const std::string& source, const std::string& entry_name,
                    const std::string& what) {
  if (!value.is_object()) {
    throw DataError(entry_name, fmt::format("{}: {}: must be a JSON object", source, what));
  }
}

}  // namespace zebc::skeleton::json_reader

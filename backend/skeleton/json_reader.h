// Strict reading of the skeleton file's JSON: parse errors and duplicate
// object keys become DataError, and typed field accessors throw a message
// naming the entry being read ("block `elbow_l`: field `length` must be a
// number") instead of a bare nlohmann exception.
#pragma once

#include <string>
#include <string_view>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace zebc::skeleton::json_reader {

using Json = nlohmann::json;

// Parses `text`; rejects invalid JSON and duplicate keys in any object.
Json parse_strict(std::string_view text, const std::string& source);

// Reads fields of `object`, which belongs to `entry` (e.g. "block `elbow_l`").
// `entry_name` is the bare name DataError::entry() reports.
class Reader {
 public:
  Reader(const Json& object, std::string source, std::string entry_name, std::string what);

  bool has(const char* key) const;
  const Json& get(const char* key) const;  // required
  std::string string(const char* key) const;
  std::string string_or(const char* key, std::string fallback) const;
  double number(const char* key) const;
  double number_or(const char* key, double fallback) const;
  int integer(const char* key) const;
  bool boolean_or(const char* key, bool fallback) const;
  Eigen::Vector3d vector3(const char* key) const;
  const Json& array(const char* key) const;        // required array
  const Json& object(const char* key) const;       // required object

  // Throws DataError("<source>: <what>: <message>").
  [[noreturn]] void fail(const std::string& message) const;
  const std::string& entry_name() const { return entry_name_; }
  const std::string& source() const { return source_; }
  const std::string& what() const { return what_; }

 private:
  const Json& object_;
  std::string source_;
  std::string entry_name_;
  std::string what_;
};

// Checks that `value` is an object, else throws naming the entry.
void require_object(const Json& value, const std::string& source, const std::string& entry_name,
                    const std::string& what);
Eigen::Vector3d to_vector3(const Json& value, const Reader& context, const char* key);

}  // namespace zebc::skeleton::json_reader

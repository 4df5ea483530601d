// Which files `zebc compile` writes: `--format json|svg|bvh|all` and `-o OUT`.
// With one format, OUT is the file itself (stdout without -o). With `all`,
// OUT is a path prefix: OUT.json, OUT.svg (and OUT.bvh once the BVH writer
// lands), a trailing .json/.svg/.bvh on OUT being dropped first; `all` needs -o.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace zebc::driver {

enum class OutputFormat { json, svg, bvh };

struct OutputPlan {
  struct Item {
    OutputFormat format;
    std::string path;  // "" for stdout
  };
  std::vector<Item> items;
};

const char* format_extension(OutputFormat f);  // ".json", ".svg", ".bvh"

// The plan, or nullopt after reporting a usage error on stderr as
// `zebc compile: error: ...` (an unknown format, `all` without -o, an OUT
// that names a directory).
std::optional<OutputPlan> plan_outputs(const std::string& format, const std::string& output);

}  // namespace zebc::driver

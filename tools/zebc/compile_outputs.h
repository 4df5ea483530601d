// Which files `zebc compile` writes: `--format json|svg|bvh|gltf|glb|html|all`
// and `-o OUT`. With one format, OUT is the file itself (stdout without -o).
// With `all`, OUT is a path prefix: OUT.json, OUT.bvh, OUT.svg, OUT.gltf,
// OUT.html, a trailing extension of one of the formats on OUT being dropped first; `all` needs
// -o (and leaves out .glb, the .gltf's binary twin).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace zebc::driver {

enum class OutputFormat { json, svg, bvh, gltf, glb, html };

struct OutputPlan {
  struct Item {
    OutputFormat format;
    std::string path;  // "" for stdout
  };
  std::vector<Item> items;
};

const char* format_extension(OutputFormat f);  // ".json", ".svg", ".bvh", ".gltf", ".glb", ".html"

// The plan, or nullopt after reporting a usage error on stderr as
// `zebc compile: error: ...` (an unknown format, `all` without -o, an OUT
// that names a directory).
std::optional<OutputPlan> plan_outputs(const std::string& format, const std::string& output);

}  // namespace zebc::driver

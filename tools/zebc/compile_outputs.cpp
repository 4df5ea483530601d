#include "tools/zebc/compile_outputs.h"

#include <filesystem>
#include <iostream>

namespace zebc::driver {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::optional<OutputPlan> usage(const std::string& message) {
  std::cerr << "zebc compile: error: " << message << "\n";
  return std::nullopt;
}

// The formats `all` writes: every format zebc can write but .glb, the
// .gltf's binary twin.
constexpr OutputFormat kAll[] = {OutputFormat::json, OutputFormat::bvh, OutputFormat::svg, OutputFormat::gltf,
                                 OutputFormat::html};
constexpr OutputFormat kEvery[] = {OutputFormat::json, OutputFormat::svg, OutputFormat::bvh, OutputFormat::gltf,
                                   OutputFormat::glb, OutputFormat::html};
constexpr const char* kNames[] = {"json", "svg", "bvh", "gltf", "glb", "html"};

}  // namespace

const char* format_extension(OutputFormat f) {
  switch (f) {
    case OutputFormat::json: return ".json";
    case OutputFormat::svg: return ".svg";
    case OutputFormat::bvh: return ".bvh";
    case OutputFormat::gltf: return ".gltf";
    case OutputFormat::glb: return ".glb";
    case OutputFormat::html: return ".html";
  }
  return "";
}

std::optional<OutputPlan> plan_outputs(const std::string& format, const std::string& output) {
  if (!output.empty()) {
    std::error_code ec;
    if (output.back() == '/' || std::filesystem::is_directory(output, ec))
      return usage("`" + output + "` is a directory; -o takes a file (or, with --format all, a path prefix)");
  }
  OutputPlan plan;
  if (format == "all") {
    if (output.empty()) return usage("--format all writes several files: give -o OUT (a path prefix)");
    std::string prefix = output;
    for (OutputFormat f : kEvery)
      if (ends_with(prefix, format_extension(f))) prefix.resize(prefix.size() - std::string(format_extension(f)).size());
    if (prefix.empty() || prefix.back() == '/') return usage("`" + output + "` leaves no file name once its extension is dropped");
    for (OutputFormat f : kAll) plan.items.push_back({f, prefix + format_extension(f)});
    return plan;
  }
  for (std::size_t k = 0; k < std::size(kEvery); ++k) {
    if (format != kNames[k]) continue;
    plan.items.push_back({kEvery[k], output});
    return plan;
  }
  return usage("unknown --format `" + format + "` (expected json, svg, bvh, gltf, glb, html or all)");
}

}  // namespace zebc::driver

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

// The formats `all` writes: every format zebc can write today.
constexpr OutputFormat kAll[] = {OutputFormat::json, OutputFormat::svg};

}  // namespace

const char* format_extension(OutputFormat f) {
  switch (f) {
    case OutputFormat::json: return ".json";
    case OutputFormat::svg: return ".svg";
    case OutputFormat::bvh: return ".bvh";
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
    for (OutputFormat f : {OutputFormat::json, OutputFormat::svg, OutputFormat::bvh})
      if (ends_with(prefix, format_extension(f))) prefix.resize(prefix.size() - std::string(format_extension(f)).size());
    if (prefix.empty() || prefix.back() == '/') return usage("`" + output + "` leaves no file name once its extension is dropped");
    for (OutputFormat f : kAll) plan.items.push_back({f, prefix + format_extension(f)});
    return plan;
  }
  if (format == "json") {
    plan.items.push_back({OutputFormat::json, output});
  } else if (format == "svg") {
    plan.items.push_back({OutputFormat::svg, output});
  } else if (format == "bvh") {
    return usage("--format bvh is not available yet: the animation and its BVH writer (issue 7) have not landed");
  } else {
    return usage("unknown --format `" + format + "` (expected json, svg, bvh or all)");
  }
  return plan;
}

}  // namespace zebc::driver

// The machine renderers: JSON Lines and SARIF 2.1.0.
#include <cctype>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "frontend/diagnostics/render.h"
#include "frontend/source/source_manager.h"
#include "frontend/source/stdlib_name.h"
#include "frontend/source/uri.h"

namespace zebc::diag {
namespace {
using nlohmann::json;

json position(const SourceManager& sm, FileId f, std::uint32_t offset) {
  LineColumn lc = sm.line_column(f, offset);
  return {{"line", lc.line}, {"column", lc.column}, {"offset", offset}};
}

json range_json(const SourceManager& sm, SourceRange r) {
  return {{"file", sm.display_name(r.file)},
          {"begin", position(sm, r.file, r.begin)},
          {"end", position(sm, r.file, r.end)}};
}

const char* fixit_kind(FixIt::Kind k) {
  switch (k) {
    case FixIt::Kind::Insert: return "insert";
    case FixIt::Kind::Remove: return "remove";
    case FixIt::Kind::Replace: return "replace";
  }
  return "insert";
}

// Strings from user files may hold invalid UTF-8; never let dump() throw.
std::string dump(const json& j, int indent = -1) {
  return j.dump(indent, ' ', false, json::error_handler_t::replace);
}

json diagnostic_json(const Diagnostic& d, const SourceManager& sm) {
  json j;
  j["code"] = std::string(info(d.code).id);
  j["severity"] = severity_name(d.severity);
  j["message"] = d.message;
  if (d.range && d.range->valid()) {
    j["file"] = sm.display_name(d.range->file);
    j["range"] = range_json(sm, *d.range);
  } else {
    j["file"] = nullptr;
    j["range"] = nullptr;
  }
  j["labels"] = json::array();
  for (const auto& l : d.labels)
    if (l.range.valid()) j["labels"].push_back({{"message", l.message}, {"range", range_json(sm, l.range)}});
  j["notes"] = json::array();
  for (const auto& n : d.notes) {
    json nj = {{"message", n.message}};
    nj["range"] = (n.range && n.range->valid()) ? range_json(sm, *n.range) : json(nullptr);
    j["notes"].push_back(nj);
  }
  j["fixits"] = json::array();
  for (const auto& f : d.fixits) {
    json fj = {{"kind", fixit_kind(f.kind)}, {"text", f.text}, {"message", f.message}};
    fj["range"] = f.range.valid() ? range_json(sm, f.range) : json(nullptr);
    j["fixits"].push_back(fj);
  }
  return j;
}

const char* sarif_level(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}


// A stdlib file (`<stdlib>/REL`) is REL against the base `STDLIB`, which
// the run's originalUriBaseIds resolves (stdlib_base_uri); other files
// keep the path they were given.
constexpr const char* kStdlibBase = "STDLIB";

json artifact_location(const SourceManager& sm, FileId f) {
  if (auto rel = stdlib_relative(sm.display_name(f)))
    return {{"uri", percent_encoded_path(std::string(*rel))}, {"uriBaseId", kStdlibBase}};
  return {{"uri", percent_encoded_path(sm.name(f))}};
}

// The stdlib directory as an absolute `file://` URI ending in `/`, from
// `f`'s path less its REL.
std::optional<std::string> stdlib_base_uri(const SourceManager& sm, FileId f) {
  namespace fs = std::filesystem;
  const auto rel = stdlib_relative(sm.display_name(f));
  if (!rel) return std::nullopt;
  std::error_code ec;
  fs::path root = fs::absolute(sm.name(f), ec);
  if (!ec) root = fs::weakly_canonical(root, ec);
  if (ec) return std::nullopt;
  const fs::path below{std::string(*rel)};
  for (auto it = below.begin(); it != below.end(); ++it) root = root.parent_path();
  std::string uri = "file://" + percent_encoded_path(root.generic_string());
  if (uri.back() != '/') uri += '/';
  return uri;
}

// The base of the stdlib files the diagnostics point at, if any does.
std::optional<std::string> sarif_stdlib_base(const std::vector<Diagnostic>& ds, const SourceManager& sm) {
  for (const auto& d : ds) {
    std::vector<SourceRange> ranges;
    if (d.range && d.range->valid()) ranges.push_back(*d.range);
    for (const auto& n : d.notes)
      if (n.range && n.range->valid()) ranges.push_back(*n.range);
    for (const auto& l : d.labels)
      if (l.range.valid()) ranges.push_back(l.range);
    for (const SourceRange& r : ranges)
      if (auto base = stdlib_base_uri(sm, r.file)) return base;
  }
  return std::nullopt;
}

json sarif_location(const SourceManager& sm, SourceRange r) {
  LineColumn b = sm.line_column(r.file, r.begin), e = sm.line_column(r.file, r.end);
  return {{"physicalLocation",
           {{"artifactLocation", artifact_location(sm, r.file)},
            {"region",
             {{"startLine", b.line},
              {"startColumn", b.column},
              {"endLine", e.line},
              {"endColumn", e.column}}}}}};
}
}  // namespace

std::string render_json(const Diagnostic& d, const SourceManager& sm) {
  return dump(diagnostic_json(d, sm));
}

std::string render_sarif(const std::vector<Diagnostic>& ds, const SourceManager& sm) {
  json rules = json::array();
  for (const auto& c : catalogue()) {
    rules.push_back({{"id", std::string(c.id)},
                     {"name", std::string(c.name)},
                     {"shortDescription", {{"text", std::string(c.summary)}}},
                     {"fullDescription", {{"text", std::string(c.explanation)}}},
                     {"defaultConfiguration", {{"level", sarif_level(c.default_severity)}}}});
  }
  json results = json::array();
  for (const auto& d : ds) {
    json r = {{"ruleId", std::string(info(d.code).id)},
              {"ruleIndex", static_cast<int>(d.code)},
              {"level", sarif_level(d.severity)},
              {"message", {{"text", d.message}}}};
    r["locations"] = json::array();
    if (d.range && d.range->valid()) r["locations"].push_back(sarif_location(sm, *d.range));
    json related = json::array();
    for (const auto& n : d.notes) {
      if (!n.range || !n.range->valid()) continue;
      json loc = sarif_location(sm, *n.range);
      loc["message"] = {{"text", n.message}};
      related.push_back(loc);
    }
    for (const auto& l : d.labels) {
      if (!l.range.valid()) continue;
      json loc = sarif_location(sm, l.range);
      loc["message"] = {{"text", l.message}};
      related.push_back(loc);
    }
    // SARIF requires relatedLocations to be unique; two notes may say the same
    // thing at the same place (one macro call for two members of a cycle), so
    // each gets its index as `id`.
    for (std::size_t i = 0; i < related.size(); ++i) related[i]["id"] = i;
    if (!related.empty()) r["relatedLocations"] = related;
    results.push_back(r);
  }
  json log = {
      {"$schema", "https://json.schemastore.org/sarif-2.1.0.json"},
      {"version", "2.1.0"},
      {"runs",
       json::array({{{"tool",
                       {{"driver",
                         {{"name", "zebc"},
                          {"version", ZEBC_VERSION},
                          {"rules", rules}}}}},
                     {"results", results}}})}};
  if (const auto base = sarif_stdlib_base(ds, sm))
    log["runs"][0]["originalUriBaseIds"] = {{kStdlibBase, {{"uri", *base}}}};
  return dump(log, 2);
}

void JsonRenderer::handle(const Diagnostic& d, const SourceManager& sources) {
  out_ << render_json(d, sources) << '\n';
  out_.flush();
}

void SarifRenderer::handle(const Diagnostic& d, const SourceManager&) { collected_.push_back(d); }

void SarifRenderer::finish(const SourceManager& sources) {
  out_ << render_sarif(collected_, sources) << '\n';
  out_.flush();
}

}  // namespace zebc::diag

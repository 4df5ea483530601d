// import_file: the XML read with pugixml, each sign translated, written in
// the canonical layout and checked to parse (a translation that does not is
// an importer bug, reported as such).
#include "frontend/sigml/import.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "frontend/format/format.h"
#include "frontend/sigml/translator.h"

namespace zebc::sigml {
namespace {

SourceRange point_at(FileId file, std::ptrdiff_t offset, std::size_t size) {
  const auto at = static_cast<std::uint32_t>(std::min<std::ptrdiff_t>(std::max<std::ptrdiff_t>(offset, 0), size));
  return {file, at, at};
}

bool read_document(const SourceManager& sources, FileId file, pugi::xml_document& doc, diag::DiagnosticEngine& diags) {
  const std::string_view text = sources.contents(file);
  const pugi::xml_parse_result r = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (r) return true;
  diags.report(diag::msg::NotWellFormedXml(point_at(file, r.offset, text.size()), r.description()));
  return false;
}

// Where a diagnostic about element `at` (or the file, for none) points.
SourceRange element_point(const SourceManager& sources, FileId file, pugi::xml_node at) {
  const std::ptrdiff_t offset = at ? at.offset_debug() - 1 : 0;
  return point_at(file, offset, sources.contents(file).size());
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

bool blank(std::string_view line) { return line.find_first_not_of(" \t\r") == std::string_view::npos; }

// The origins of `before`'s lines carried to the same lines laid out in
// `after`: the layout changes spaces and blank lines, not the order of the
// others. When the counts differ (a layout that split or joined lines), the
// whole sign is from its element.
std::vector<SourceRange> laid_out_origins(const ImportedSign& sign, std::string_view before, std::string_view after) {
  std::vector<SourceRange> kept;
  const std::vector<std::string_view> was = lines_of(before), now = lines_of(after);
  for (std::size_t i = 0; i < was.size() && i < sign.line_origins.size(); ++i)
    if (!blank(was[i])) kept.push_back(sign.line_origins[i]);
  std::vector<SourceRange> out;
  std::size_t next = 0;
  for (std::string_view line : now) out.push_back(blank(line) || next >= kept.size() ? SourceRange{} : kept[next++]);
  const auto non_blank = static_cast<std::size_t>(std::count_if(now.begin(), now.end(), [](auto l) { return !blank(l); }));
  if (non_blank != kept.size()) out.assign(now.size(), SourceRange{});
  if (!out.empty()) out.front() = sign.range;
  return out;
}

// The sign's text in the canonical layout; an internal error if it does not
// parse (the importer wrote something that is not Zebedee).
void lay_out(ImportedSign& sign, diag::DiagnosticEngine& diags) {
  const format::Result r = format::format_text(sign.gloss, sign.zebedee);
  if (r.status == format::Result::Status::Ok) {
    sign.line_origins = laid_out_origins(sign, sign.zebedee, r.text);
    sign.zebedee = r.text;
    return;
  }
  diags.report(diag::msg::TranslationInvalid(sign.range, sign.gloss, r.error.empty() ? "" : ": " + r.error));
  sign.coverage = Coverage::None;
  sign.zebedee.clear();
}

}  // namespace

bool is_sigml_path(std::string_view path) {
  if (path.size() < 6) return false;
  std::string ext(path.substr(path.size() - 6));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".sigml";
}

std::string joined_text(const ImportedFile& file) {
  std::string text;
  for (const ImportedSign& sign : file.signs)
    if (sign.coverage != Coverage::None) text += (text.empty() ? "" : "\n") + sign.zebedee;
  return text;
}

std::vector<std::uint32_t> sign_offsets(const ImportedFile& file) {
  std::vector<std::uint32_t> offsets;
  std::uint32_t at = 0;
  for (const ImportedSign& sign : file.signs) {
    if (sign.coverage == Coverage::None) continue;
    if (!offsets.empty()) at += 1;  // the blank line between two (joined_text)
    offsets.push_back(at);
    at += static_cast<std::uint32_t>(sign.zebedee.size());
  }
  return offsets;
}

std::vector<TextOrigin> joined_origins(const ImportedFile& file) {
  std::vector<TextOrigin> origins;
  const std::vector<std::uint32_t> offsets = sign_offsets(file);
  std::size_t written = 0;
  for (const ImportedSign& sign : file.signs) {
    if (sign.coverage == Coverage::None) continue;
    std::uint32_t at = offsets[written++];
    const std::vector<std::string_view> lines = lines_of(sign.zebedee);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (i < sign.line_origins.size() && sign.line_origins[i].valid()) origins.push_back({at, sign.line_origins[i]});
      at += static_cast<std::uint32_t>(lines[i].size() + 1);
    }
  }
  return origins;
}

ImportedFile import_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags) {
  ImportedFile out;
  pugi::xml_document doc;
  if (!read_document(sources, file, doc, diags)) {
    out.malformed = true;
    return out;
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "sigml") {
    diags.report(diag::msg::RootNotSigml(element_point(sources, file, root), root.name()));
    out.malformed = true;
    return out;
  }
  Translator translator(sources, file, diags);
  for (pugi::xml_node sign : root.children()) {
    if (sign.type() != pugi::node_element) continue;
    if (std::string_view(sign.name()) != "hamgestural_sign") {
      diags.report(diag::msg::NotAGesturalSign(element_point(sources, file, sign), sign.name()));
      continue;
    }
    ImportedSign imported = translator.translate(sign);
    if (imported.coverage != Coverage::None) lay_out(imported, diags);
    out.signs.push_back(std::move(imported));
  }
  if (out.signs.empty()) {
    diags.report(diag::msg::NoGesturalSign(element_point(sources, file, root)));

    out.malformed = true;
  }
  return out;
}

}  // namespace zebc::sigml

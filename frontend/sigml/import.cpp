// import_file: the XML read with pugixml, each sign translated, written in
// the canonical layout and checked to parse (a translation that does not is
// an importer bug, reported as such).
#include "frontend/sigml/import.h"

#include <pugixml.hpp>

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
  diags.report(diag::Diagnostic::make(diag::Code::SigmlMalformed,
                                      fmt::format("the file is not well-formed XML: {}", r.description()),
                                      point_at(file, r.offset, text.size())));
  return false;
}

void not_gestural(const SourceManager& sources, FileId file, pugi::xml_node at, std::string message,
                  diag::DiagnosticEngine& diags) {
  const std::ptrdiff_t offset = at ? at.offset_debug() - 1 : 0;
  diags.report(diag::Diagnostic::make(diag::Code::SigmlNotGestural, std::move(message),
                                      point_at(file, offset, sources.contents(file).size())));
}

// The sign's text in the canonical layout; an internal error if it does not
// parse (the importer wrote something that is not Zebedee).
void lay_out(ImportedSign& sign, diag::DiagnosticEngine& diags) {
  const format::Result r = format::format_text(sign.gloss, sign.zebedee);
  if (r.status == format::Result::Status::Ok) {
    sign.zebedee = r.text;
    return;
  }
  auto d = diag::Diagnostic::make(diag::Code::InternalError,
                                  fmt::format("the translation of `{}` is not valid Zebedee (an importer bug){}",
                                              sign.gloss, r.error.empty() ? "" : ": " + r.error),
                                  sign.range);
  diags.report(std::move(d));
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

ImportedFile import_file(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags) {
  ImportedFile out;
  pugi::xml_document doc;
  if (!read_document(sources, file, doc, diags)) {
    out.malformed = true;
    return out;
  }
  const pugi::xml_node root = doc.document_element();
  if (std::string_view(root.name()) != "sigml") {
    not_gestural(sources, file, root, fmt::format("the root element is `<{}>`, not `<sigml>`", root.name()), diags);
    out.malformed = true;
    return out;
  }
  Translator translator(sources, file, diags);
  for (pugi::xml_node sign : root.children()) {
    if (sign.type() != pugi::node_element) continue;
    if (std::string_view(sign.name()) != "hamgestural_sign") {
      not_gestural(sources, file, sign,
                   fmt::format("`<{}>` is not a gestural sign (`<hamgestural_sign>`); it is left out", sign.name()),
                   diags);
      continue;
    }
    ImportedSign imported = translator.translate(sign);
    if (imported.coverage != Coverage::None) lay_out(imported, diags);
    out.signs.push_back(std::move(imported));
  }
  if (out.signs.empty()) {
    not_gestural(sources, file, root, "the file holds no `<hamgestural_sign>`", diags);
    out.malformed = true;
  }
  return out;
}

}  // namespace zebc::sigml

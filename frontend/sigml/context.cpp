// The importer's diagnostics: every one at the XML element (or attribute)
// it is about, and each left-out part recorded for `--summary`.
#include <algorithm>
#include <cstring>

#include <fmt/format.h>

#include "frontend/sigml/translator.h"

namespace zebc::sigml {

Translator::Translator(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags)
    : sources_(sources), file_(file), diags_(diags) {}

SourceRange Translator::element_range(pugi::xml_node e) const {
  const std::ptrdiff_t at = e.offset_debug();
  if (at <= 0) return {file_, 0, 0};
  const auto begin = static_cast<std::uint32_t>(at - 1);  // the `<`
  return {file_, begin, static_cast<std::uint32_t>(at + std::strlen(e.name()))};
}

// pugixml keeps no position for attributes: find `name=` inside the element's
// start tag.
SourceRange Translator::attribute_range(pugi::xml_node e, std::string_view attribute) const {
  const SourceRange tag = element_range(e);
  const std::string_view text = sources_.contents(file_);
  const std::size_t close = text.find('>', tag.end);
  const std::string_view start_tag = text.substr(tag.begin, close == std::string_view::npos ? text.npos : close - tag.begin);
  for (std::size_t at = start_tag.find(attribute); at != std::string_view::npos; at = start_tag.find(attribute, at + 1)) {
    const bool alone = start_tag[at - 1] == ' ' || start_tag[at - 1] == '\t' || start_tag[at - 1] == '\n';
    std::size_t eq = at + attribute.size();
    while (eq < start_tag.size() && start_tag[eq] == ' ') ++eq;
    if (!alone || eq >= start_tag.size() || start_tag[eq] != '=') continue;
    const char quote = eq + 1 < start_tag.size() ? start_tag[eq + 1] : '"';
    const std::size_t end = start_tag.find(quote, eq + 2);
    const std::size_t stop = end == std::string_view::npos ? start_tag.size() : end + 1;
    return {file_, static_cast<std::uint32_t>(tag.begin + at), static_cast<std::uint32_t>(tag.begin + stop)};
  }
  return tag;
}

bool Translator::first_report(pugi::xml_node e, std::string_view attribute) {
  return reported_.insert({e.offset_debug(), std::string(attribute)}).second;
}

void Translator::unsupported(pugi::xml_node e, std::string_view attribute, std::string what) {
  if (!first_report(e, attribute)) return;
  const SourceRange at = attribute.empty() ? element_range(e) : attribute_range(e, attribute);
  diags_.report(diag::msg::NotTranslated(at, what));
  sign_->missing.push_back(what);
  sign_->coverage = Coverage::Partial;
}

void Translator::invalid_value(pugi::xml_node e, std::string_view attribute, std::string_view expected) {
  if (!first_report(e, attribute)) return;
  const std::string value = e.attribute(std::string(attribute).c_str()).value();
  auto d = diag::msg::NotAValueOf(attribute_range(e, attribute), attribute, value, e.name());
  d.note(diag::msg::AttributeTakes(attribute, expected));
  diags_.report(std::move(d));
  sign_->missing.push_back(fmt::format("value `{}=\"{}\"`", attribute, value));
  sign_->coverage = Coverage::Partial;
}

void Translator::missing_attribute(pugi::xml_node e, std::string_view attribute) {
  if (!first_report(e, attribute)) return;
  diags_.report(diag::msg::AttributeMissing(element_range(e), e.name(), attribute));
  sign_->missing.push_back(fmt::format("`{}` without `{}`", e.name(), attribute));
  sign_->coverage = Coverage::Partial;
}

void Translator::unknown_element(pugi::xml_node e, std::string_view parent_kind) {
  diags_.report(diag::msg::NotAnElementOf(element_range(e), e.name(), parent_kind));
  sign_->missing.push_back(fmt::format("element `{}`", e.name()));
  sign_->coverage = Coverage::Partial;
}

void Translator::contradiction(pugi::xml_node e, diag::Diagnostic d) {
  d.range = element_range(e);
  diags_.report(std::move(d));
  sign_->missing.push_back(fmt::format("contradiction in `{}`", e.name()));
  sign_->coverage = Coverage::Partial;
}

void Translator::check_attributes(pugi::xml_node e, const std::vector<std::string_view>& known,
                                  const std::vector<std::string_view>& not_translated) {
  for (pugi::xml_attribute a : e.attributes()) {
    const std::string_view name = a.name();
    if (std::find(not_translated.begin(), not_translated.end(), name) != not_translated.end()) {
      unsupported(e, name, fmt::format("attribute `{}` of `{}`", name, e.name()));
      continue;
    }
    if (std::find(known.begin(), known.end(), name) != known.end() || !first_report(e, name)) continue;
    auto d = diag::msg::NotAnAttributeOf(attribute_range(e, name), name, e.name());
    std::vector<std::string_view> all(known.begin(), known.end());
    all.insert(all.end(), not_translated.begin(), not_translated.end());
    d.note(all.empty() ? diag::msg::ElementTakesNoAttribute(e.name())
                       : diag::msg::ElementTakesAttributes(e.name(), fmt::format("{}", fmt::join(all, ", "))));

    diags_.report(std::move(d));
    sign_->missing.push_back(fmt::format("attribute `{}`", name));
    sign_->coverage = Coverage::Partial;
  }
}

std::optional<Vec> Translator::direction_attribute(pugi::xml_node e, const char* attribute) {
  const pugi::xml_attribute a = e.attribute(attribute);
  if (!a) return std::nullopt;
  const ParsedDirection d = parse_direction(a.value());
  if (d.vec) return d.vec;
  invalid_value(e, attribute,
                d.error == DirectionError::Opposed
                    ? "a direction that does not go two opposite ways at once (u and d, o and i, l and r)"
                    : "a direction written with the letters u d o i l r (up, down, out, in, left, right)");
  return std::nullopt;
}

Length Translator::dep(std::string_view name) {
  const Distance& d = distance(name);
  draft.deps.emplace(std::string(name), std::make_pair(d.units, std::string(d.meaning)));
  return Length{std::string(name), 1};
}

std::vector<Hand> hands_of(const Symmetry& s, std::optional<Hand> only) {
  if (only) return {*only};
  if (s.both_hands) return {Hand::Strong, Hand::Weak};
  return {Hand::Strong};
}

}  // namespace zebc::sigml

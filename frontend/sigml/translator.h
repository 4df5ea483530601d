// The importer's working state while it translates one sign: where it is in
// the XML (for diagnostics), what it has left out, and the timeline so far.
#pragma once

#include <pugixml.hpp>

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "frontend/diagnostics/engine.h"
#include "frontend/diagnostics/messages.h"
#include "frontend/sigml/import.h"
#include "frontend/sigml/sign_model.h"
#include "frontend/sigml/tables.h"

namespace zebc::sigml {

// How a sign's two hands relate (`sign_manual`'s attributes).
struct Symmetry {
  bool both_hands = false;
  bool mirrored = false;  // lr_symm: the weak hand is the strong one seen in a mirror
};

class Translator {
 public:
  Translator(const SourceManager& sources, FileId file, diag::DiagnosticEngine& diags);

  ImportedSign translate(pugi::xml_node sign);

  // ---- diagnostics (context.cpp)
  SourceRange element_range(pugi::xml_node e) const;
  SourceRange attribute_range(pugi::xml_node e, std::string_view attribute) const;
  void unsupported(pugi::xml_node e, std::string_view attribute, std::string what);
  void invalid_value(pugi::xml_node e, std::string_view attribute, std::string_view expected);
  void missing_attribute(pugi::xml_node e, std::string_view attribute);
  // False when this element's attribute was already reported (an element
  // read for both hands is reported once).
  bool first_report(pugi::xml_node e, std::string_view attribute);
  void unknown_element(pugi::xml_node e, std::string_view parent_kind);
  // Reports `d`, a contradiction message with its note, at `e`.
  void contradiction(pugi::xml_node e, diag::Diagnostic d);
  // Reports every attribute of `e` not in `known` (unknown: an error) or in
  // `unsupported` (known to HamNoSys, not translated: a warning).
  void check_attributes(pugi::xml_node e, const std::vector<std::string_view>& known,
                        const std::vector<std::string_view>& not_translated = {});
  std::optional<Vec> direction_attribute(pugi::xml_node e, const char* attribute);
  Length dep(std::string_view name);  // declares it in the sign

  // ---- the manual part (translate_manual.cpp)
  void manual(pugi::xml_node sign_manual);
  void posture_item(pugi::xml_node e, std::optional<Hand> only = {});
  void read_posture_item(pugi::xml_node e, std::optional<Hand> only);
  bool is_posture_item(pugi::xml_node e) const;
  void motion_item(pugi::xml_node e);
  void start(SourceRange fallback);
  void out_of_phase(std::size_t first_step);
  void nonmanual(pugi::xml_node n);
  std::vector<std::string> header(const ImportedSign& sign) const;

  // ---- hand configurations (translate_handconfig.cpp)
  void handconfig(pugi::xml_node e, Posture& into, std::optional<Hand> only = {});
  void split_handconfig(pugi::xml_node e, Posture& into);

  // ---- locations (translate_location.cpp)
  void location_bodyarm(pugi::xml_node e, Posture& into, std::optional<Hand> only = {});
  void location_hand(pugi::xml_node e, Posture& into, Hand placed);
  void handconstellation(pugi::xml_node e, Posture& into);
  void split_location(pugi::xml_node e, Posture& into);
  Point neutral_space(Hand h);
  std::optional<Point> place_of(pugi::xml_node e, const char* location, const char* side_attr,
                                std::optional<BodyLocation>& loc, Hand h);
  std::optional<HandSite> hand_part(pugi::xml_node e);
  std::optional<HandSite> hand_site(pugi::xml_node e, std::string_view prefix, std::size_t digit_index);
  std::optional<Point> hand_target(pugi::xml_node e);
  void place_default(Posture& p, Hand h);

  // ---- motions (translate_motion.cpp): each returns the steps it adds after `from`
  std::vector<Step> motion(pugi::xml_node e, const Posture& from, std::optional<Hand> only = {});
  std::vector<Step> motion_steps(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::optional<Vec> between_directions(pugi::xml_node e, const char* name);
  std::vector<Step> directed(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> circular(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> wrist(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> hold(pugi::xml_node e, const Posture& from);
  std::vector<Step> finger_play(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> targeted(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> sequence(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> parallel(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> repeated(pugi::xml_node e, const Posture& from, std::optional<Hand> only);
  std::vector<Step> split(pugi::xml_node e, const Posture& from);
  std::vector<Step> combine(std::vector<Step> a, std::vector<Step> b, const Posture& from);

  Symmetry symmetry;
  Posture current;
  SignDraft draft;

 private:
  const SourceManager& sources_;
  FileId file_;
  diag::DiagnosticEngine& diags_;
  ImportedSign* sign_ = nullptr;
  bool started_ = false;  // the first key posture has been written
  SourceRange first_item_;  // the initial posture's first element
  std::array<HandSite, 2> constellation_;  // the sites of the last handconstellation
  std::set<std::pair<std::ptrdiff_t, std::string>> reported_;  // (element offset, attribute) already reported
};

// The hands a statement concerns: the strong one, and the weak one when both
// move (or `only`).
std::vector<Hand> hands_of(const Symmetry& s, std::optional<Hand> only);

}  // namespace zebc::sigml

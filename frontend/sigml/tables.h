// The HamNoSys vocabulary the importer knows, and what each word becomes in
// Zebedee (docs/sigml.md has the same tables for people).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "frontend/sigml/sign_model.h"

namespace zebc::sigml {

// A handshape's four fingers (index, middle, ring, little) and its thumb, as
// the state names of stdlib/hamnosys.zbd (`#HN_I_straight`, `#HN_T_across`).
struct HandshapeDefinition {
  std::array<std::string_view, 4> fingers;
  std::string_view thumb;
};

std::optional<HandshapeDefinition> handshape_definition(std::string_view name);
bool is_finger_bend(std::string_view word);    // bent round hooked dblbent dblhooked
bool is_thumb_position(std::string_view word);  // out across opposed

// A body location (`location_bodyarm`): the site, whether it has a sided
// form, the region (for the distance in front of it), and the way out of its
// surface.
enum class Region { Head, Torso, Arm };
struct BodyLocation {
  std::string_view site;
  bool sided = false;     // the site takes a side argument
  bool centred = true;    // it also has a form without one (the midline)
  Region region = Region::Torso;
  Vec out = {0, 0, 1};    // away from the surface, for the signer's right side
  Vec shift = {};         // units added to the site (e.g. below the chin)
  char default_side = 'r';  // the side of a sided-only site when none is given
};

std::optional<BodyLocation> body_location(std::string_view name);

// A site of a hand (`location_hand`): `location` and `digits` (1 the thumb ..
// 5 the little finger) and `side` (palmar, dorsal) as one site of
// stdlib/skeleton.json; nullopt for an unknown combination.
std::optional<HandSite> hand_location(std::string_view location, int digit, std::string_view side);

// The distances and sizes HamNoSys implies, as the dependencies an imported
// sign declares (docs/sigml.md, "Distances").
struct Distance {
  std::string_view dep;
  double units;
  std::string_view meaning;
};
const Distance& distance(std::string_view dep);

}  // namespace zebc::sigml

#include "backend/viewer/view_data.h"

#include <cmath>
#include <fmt/format.h>

#include "backend/animation/bone_tracks.h"
#include "backend/animation/gltf_body.h"

namespace zebc::viewer {
namespace {

using nlohmann::json;

// Five decimals: 10 micrometres, 1e-5 of a quaternion's component; enough
// to draw, and the page stays small.
double rounded(double v) {
  const double r = std::round(v * 1e5) / 1e5;
  return r == 0 ? 0.0 : r;
}

json vec3(const Eigen::Vector3d& v, double scale) {
  return json::array({rounded(v.x() * scale), rounded(v.y() * scale), rounded(v.z() * scale)});
}

json numbers(const std::vector<float>& values) {
  json out = json::array();
  for (float v : values) out.push_back(rounded(v));
  return out;
}

// A JSON output's point in centimetres, in metres (null stays null).
json metres(const json& cm) {
  if (!cm.is_array()) return nullptr;
  json out = json::array();
  for (const json& c : cm) out.push_back(rounded(c.get<double>() / 100.0));
  return out;
}

json skeleton_view(const skeleton::Model& model) {
  const double m = model.unit_cm / 100.0;
  const skeleton::PerBone<Eigen::Vector3d> offsets = animation::rest_offsets(model);
  json bones = json::array();
  for (skeleton::BoneId i : offsets.ids()) {
    const skeleton::BoneId parent = model.bone_parent[i];
    bones.push_back({{"name", model.bone_name[i]},
                     {"parent", parent.valid() ? json(parent.index) : json(-1)},
                     {"offset", vec3(offsets[i], 1.0)},
                     {"side", std::string(ir::side_word(model.bone_side[i]))}});
  }
  // A part's ends in its bone's joint frame: at rest every frame is aligned
  // with the world, so that is the world point less the joint's position.
  skeleton::PerBone<Eigen::Vector3d> joint(offsets.size());
  for (skeleton::BoneId i : offsets.ids()) {
    const skeleton::BoneId p = model.bone_parent[i];
    joint[i] = offsets[i] + (p.valid() ? joint[p] : Eigen::Vector3d::Zero());
  }
  json parts = json::array();
  for (const animation::BodyPart& part : animation::body_parts(model)) {
    const Eigen::Vector3d at = joint[part.bone] / m;  // units
    parts.push_back({{"bone", part.bone.index},
                     {"a", vec3(part.a - at, m)},
                     {"b", vec3(part.b - at, m)},
                     {"radius", rounded(part.radius * m)},
                     {"color", vec3(part.color, 1.0)}});
  }
  return {{"bones", std::move(bones)}, {"parts", std::move(parts)}};
}

// A string member, "" when absent or not a string (a null file).
std::string text_of(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

// A number member, 0 when absent or not a number (a null score).
double number_of(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

const char* status(const json& c) {
  if (const auto met = c.find("met"); met != c.end() && met->is_boolean() && met->get<bool>()) return "met";
  return number_of(c, "score") >= kApproximateScore ? "approximate" : "unmet";
}

json constraint_view(const json& c, SourceLines& sources) {
  const std::string range = text_of(c, "range");
  json expansion = json::array();
  for (const json& f : c.value("expansion", json::array())) {
    const std::string call = text_of(f, "call"), name = text_of(f, "macro");
    const std::string macro = name.empty() ? "For" : name;
    expansion.push_back(fmt::format("{} at {}", macro, SourceLines::location(call)));
  }
  json out = {{"kind", text_of(c, "kind")},
              {"subject", text_of(c, "subject")},
              {"label", text_of(c, "label")},
              {"source", sources.text(range)},
              {"location", SourceLines::location(range)},
              {"expansion", std::move(expansion)},
              {"status", status(c)},
              {"score", number_of(c, "score")},
              {"residual", number_of(c, "residual")},
              {"residual_unit", text_of(c, "residual_unit")}};
  const bool place = out["kind"] == "place";
  out["target"] = place ? metres(c.value("target", json())) : c.value("target", json());
  out["value"] = place ? metres(c.value("value", json())) : c.value("value", json());
  if (!place) out["origin"] = metres(c.value("origin", json()));
  return out;
}

json key_posture_view(const json& k, SourceLines& sources) {
  json constraints = json::array();
  for (const json& c : k.at("constraints")) constraints.push_back(constraint_view(c, sources));
  return {{"number", k.at("index").get<int>() + 1},
          {"start_s", k.at("time").at("start_s")},
          {"hold_s", k.at("time").at("duration_s")},
          {"ik_score", k.at("ik_score")},
          {"comfort", k.at("comfort")},
          {"accepted", k.at("accepted")},
          {"constraints", std::move(constraints)}};
}

json sign_view(const skeleton::Model& model, const json& sign, const animation::Animation& a, SourceLines& sources) {
  json times = json::array(), key_postures = json::array(), rotations = json::array();
  for (const animation::Frame& f : a.frames) times.push_back(rounded(f.time_s));
  for (const json& k : sign.at("key_postures")) key_postures.push_back(key_posture_view(k, sources));
  const animation::BoneTracks tracks = animation::bone_tracks(model, a);
  for (const std::vector<float>& r : tracks.rotations) rotations.push_back(numbers(r));
  return {{"name", sign.at("name")},
          {"range", sign.at("range")},
          {"handedness", sign.at("handedness")},
          {"duration_s", sign.at("duration").at("seconds")},
          {"fps", a.fps},
          {"times", std::move(times)},
          {"rotations", std::move(rotations)},
          {"root_translation", numbers(tracks.root_path)},
          {"key_postures", std::move(key_postures)}};
}

json diagnostic_view(const json& d, SourceLines& sources) {
  std::string location = text_of(d, "file"), line;
  if (const auto r = d.find("range"); r != d.end() && r->is_object()) {
    const std::string file = r->contains("file") ? text_of(*r, "file") : location;
    const json begin = r->value("begin", json::object());
    location = fmt::format("{}:{}:{}", file, begin.value("line", 0), begin.value("column", 0));
    line = sources.line(fmt::format("{}-0:0", location));
  }
  json notes = json::array();
  for (const json& n : d.value("notes", json::array())) notes.push_back(text_of(n, "message"));
  return {{"code", text_of(d, "code")},
          {"severity", text_of(d, "severity")},
          {"message", text_of(d, "message")},
          {"location", location},
          {"source", line},
          {"notes", std::move(notes)}};
}

}  // namespace

json view(const skeleton::Model& model, const json& output, const std::vector<animation::Animation>& animations,
          const std::string& label, SourceLines& sources) {
  const json& signs = output.at("signs");
  if (signs.size() != animations.size())
    throw ViewError(fmt::format("{}: {} signs but {} animations", label, signs.size(), animations.size()));
  json out = {{"label", label}, {"skeleton", skeleton_view(model)}, {"signs", json::array()}, {"diagnostics", json::array()}};
  for (std::size_t i = 0; i < signs.size(); ++i) out["signs"].push_back(sign_view(model, signs[i], animations[i], sources));
  out["diagnostics"] = diagnostic_views(output.value("diagnostics", json::array()), sources);
  return out;
}

json diagnostic_views(const json& diagnostics, SourceLines& sources) {
  json out = json::array();
  for (const json& d : diagnostics) out.push_back(diagnostic_view(d, sources));
  return out;
}

json page_data(std::vector<json> views, double acceptance, const json& watch) {
  return {{"format", "zebc-view"},
          {"version", kViewFormatVersion},
          {"acceptance", acceptance},
          {"approximate", kApproximateScore},
          {"watch", watch},
          {"views", std::move(views)}};
}

}  // namespace zebc::viewer

// The viewer's data and page (backend/viewer): the skeleton and the motion
// as the page rebuilds them (bone offsets and rotation tracks composed give
// our forward kinematics back), constraint statuses and units, the frames
// read back from a JSON output, and a page that cannot be cut by its own
// contents.
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "backend/animation/gltf_body.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/viewer/page.h"
#include "backend/viewer/view_data.h"
#include "solver_fixture.h"

namespace zebc::testing {
namespace {

using nlohmann::json;

animation::Animation frames_of(const std::vector<skeleton::Posture>& postures) {
  animation::Animation a;
  for (std::size_t f = 0; f < postures.size(); ++f) a.frames.push_back({static_cast<double>(f) * a.frame_time_s, postures[f], 0, -1});
  return a;
}

json constraint(const char* kind, double score, bool met) {
  return {{"kind", kind}, {"subject", "@T_TIP(r)"}, {"label", "c"}, {"range", "nowhere.zbd:1:1-1:2"},
          {"expansion", json::array()}, {"score", score}, {"residual", 1.0}, {"residual_unit", "cm"}, {"met", met},
          {"target", {100.0, 50.0, -20.0}}, {"value", {0.0, 0.6, 0.8}}, {"origin", {10.0, 120.0, 30.0}}};
}

// A JSON output of one sign with one key posture and the given constraints.
json output_of(json constraints) {
  json kp = {{"index", 0}, {"time", {{"start_s", 0.0}, {"duration_s", 0.1}}}, {"ik_score", 1.0}, {"comfort", 0.5},
             {"accepted", true}, {"constraints", std::move(constraints)}};
  json sign = {{"name", "TEST"}, {"range", "nowhere.zbd:1:1-9:1"}, {"handedness", "right"},
               {"duration", {{"seconds", 0.04}, {"units", 1.0}}}, {"key_postures", json::array({kp})}};
  return {{"format", "zebc-output"}, {"signs", json::array({sign})}, {"diagnostics", json::array()}};
}

json view_of(const json& output, const animation::Animation& a) {
  viewer::SourceLines lines("stdlib");
  return viewer::view(stdlib_skeleton(), output, {a}, "test", lines);
}

Eigen::Vector3d vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

TEST(ViewerData, BoneOffsetsAndRotationTracksComposeToTheForwardKinematics) {
  const skeleton::Model& m = stdlib_skeleton();
  const skeleton::Posture p = random_posture(m, 11);
  const json v = view_of(output_of(json::array()), frames_of({skeleton::rest_posture(m), p}));
  const json& bones = v["skeleton"]["bones"];
  const json& sign = v["signs"][0];
  ASSERT_EQ(bones.size(), m.bone_name.size());
  kinematics::Data data(m);
  kinematics::forward_kinematics(m, data, p);
  // What the page does: each node at its parent's, moved by the offset
  // turned by the parent's rotation; frame 1 of the tracks.
  std::vector<Eigen::Vector3d> at(bones.size());
  std::vector<Eigen::Quaterniond> turn(bones.size());
  for (std::size_t i = 0; i < bones.size(); ++i) {
    const json& r = sign["rotations"][i];
    const Eigen::Quaterniond local(r[7].get<double>(), r[4].get<double>(), r[5].get<double>(), r[6].get<double>());
    const int parent = bones[i]["parent"].get<int>();
    if (parent < 0) {
      at[i] = Eigen::Vector3d(sign["root_translation"][3].get<double>(), sign["root_translation"][4].get<double>(),
                              sign["root_translation"][5].get<double>());
      turn[i] = local;
    } else {
      const auto pi = static_cast<std::size_t>(parent);
      at[i] = at[pi] + turn[pi] * vec(bones[i]["offset"]);
      turn[i] = turn[pi] * local;
    }
    const skeleton::BoneId bone{static_cast<std::uint32_t>(i)};  // the page's bone i
    EXPECT_LT((at[i] - data.joint_position[bone] * (m.unit_cm / 100.0)).norm(), 1e-4) << m.bone_name[bone];
  }
  EXPECT_EQ(sign["times"].size(), 2u);
  EXPECT_EQ(v["skeleton"]["parts"].size(), animation::body_parts(m).size());
}

TEST(ViewerData, ConstraintsAreMetApproximateOrUnmetInMetres) {
  json cs = json::array({constraint("place", 0.9995, true), constraint("place", 0.95, false),
                         constraint("orient_along", 0.3, false)});
  const skeleton::Model& m = stdlib_skeleton();
  const json v = view_of(output_of(cs), frames_of({skeleton::rest_posture(m)}));
  const json& out = v["signs"][0]["key_postures"][0]["constraints"];
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0]["status"], "met");
  EXPECT_EQ(out[1]["status"], "approximate");
  EXPECT_EQ(out[2]["status"], "unmet");
  EXPECT_EQ(out[0]["target"], json({1.0, 0.5, -0.2}));         // cm to metres
  EXPECT_EQ(out[2]["target"], json({100.0, 50.0, -20.0}));     // a direction stays
  EXPECT_EQ(out[2]["origin"], json({0.1, 1.2, 0.3}));
  EXPECT_FALSE(out[0].contains("origin"));
  EXPECT_EQ(v["signs"][0]["key_postures"][0]["number"], 1);
}

TEST(ViewerData, FramesAreReadBackFromAJsonOutput) {
  const skeleton::Model& m = stdlib_skeleton();
  json output = output_of(json::array());
  EXPECT_THROW(viewer::animations_of_output(m, output), viewer::ViewError);  // no --frames
  json names = json::array(), angles = json::array();
  const skeleton::Posture p = random_posture(m, 3);
  for (zebc::skeleton::DofId d : m.dofs.ids()) {
    names.push_back(m.dof(d).name);
    angles.push_back(p[d.index]);
  }
  output["signs"][0]["animation"] = {{"fps", 25.0}, {"frame_time_s", 0.04}, {"dofs", names},
                                     {"frames", json::array({{{"time_s", 0.0}, {"angles", angles}}})}};
  const auto animations = viewer::animations_of_output(m, output);
  ASSERT_EQ(animations.size(), 1u);
  EXPECT_LT((animations[0].frames[0].posture - p).norm(), 1e-12);
  output["signs"][0]["animation"]["dofs"][0] = "no_such.dof";
  EXPECT_THROW(viewer::animations_of_output(m, output), viewer::ViewError);
  output["format"] = "zebc-view";
  EXPECT_THROW(viewer::animations_of_output(m, output), viewer::ViewError);
}

viewer::PageAssets assets() {
  return {"<title>{{TITLE}}</title><style>{{CSS}}</style><script>{{THREE}}</script><script>{{ORBIT}}</script>"
          "<script>{{DATA}}</script><script>{{VIEWER}}</script>",
          "css", "viewer", "three", "orbit"};
}

TEST(ViewerPage, EveryPartGoesInItsPlaceAndTheDataCannotCloseItsScript) {
  const std::string page = viewer::viewer_page(assets(), json{{"name", "</script><b>"}}, "A & <B>");
  EXPECT_EQ(page,
            "<title>A &amp; &lt;B&gt;</title><style>css</style><script>three</script><script>orbit</script>"
            "<script>{\"name\":\"<\\/script><b>\"}</script><script>viewer</script>");
  EXPECT_EQ(json::parse(viewer::script_json(json{{"s", "a</b"}}))["s"], "a</b");
}

TEST(ViewerPage, AssetsThatWouldCutThePageAreRefused) {
  viewer::PageAssets a = assets();
  a.viewer_js = "const s = '</SCRIPT>';";
  EXPECT_THROW(viewer::viewer_page(a, json::object(), "t"), viewer::PageError);
  a = assets();
  a.template_html = "<p>{{TITLE}}</p>";
  EXPECT_THROW(viewer::viewer_page(a, json::object(), "t"), viewer::PageError);
}

}  // namespace
}  // namespace zebc::testing

// Every malformed or inconsistent skeleton file is rejected with a
// DataError that names the offending entry (issue item 2).
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "backend/skeleton/load.h"
#include "frontend/source/data_error.h"
#include "frontend/vocabulary/vocabulary.h"

namespace {

using nlohmann::json;
using zebc::skeleton::load_model_from_string;
using zebc::DataError;

// A small valid skeleton: a root bone `a`, then a group `g` of two bones.
const char* kMini = R"({
 "format": "zebc-skeleton", "version": 1, "name": "mini", "unit": {"centimetres": 7},
 "blocks": [
  {"name": "body", "parent": null, "entry": "a"},
  {"name": "a", "parent": "body", "connections": ["g"],
   "bone": {"offset": [0, 0, 0], "frame": {"x": [0, 1, 0], "z": [1, 0, 0]}, "length": 1,
            "dofs": [{"name": "flexion", "axis": "z", "min": -10, "max": 10}]}},
  {"name": "g", "parent": "body", "entry": "b", "exit": "b"},
  {"name": "b", "parent": "g", "connections": ["c"],
   "bone": {"offset": [0, 1, 0], "frame": {"x": [0, 1, 0], "z": [1, 0, 0]}, "length": 1,
            "dofs": [{"name": "flexion", "axis": "z", "min": 0, "max": 90},
                     {"name": "abduction", "axis": "y", "min": -20, "max": 20}]}},
  {"name": "c", "parent": "g",
   "bone": {"offset": [0, 1, 0], "frame": {"x": [0, 1, 0], "z": [1, 0, 0]}, "length": 1,
            "dofs": [{"name": "flexion", "axis": "z", "min": 0, "max": 90}]}}
 ],
 "dynamic_ranges": [{"dof": "b.abduction", "driver": "b.flexion", "driver_range": [0, 90],
                     "min": [-20, 0], "max": [20, 0]}],
 "distributions": [{"name": "bc", "kind": "ratio", "source": "b.flexion", "target": "c.flexion", "ratio": 0.5}],
 "vocabulary": {"sites": {"TIP": {"forms": [{"args": "none", "bone": "c", "offset": [0, 1, 0]}]}},
                "bones": {"finger": {"forms": [{"args": "none", "bone": "b", "dir": [1, 0, 0], "nrm": [0, 1, 0]}]}}}
})";

json mini() { return json::parse(kMini); }
json& block(json& doc, const std::string& name) {
  for (json& b : doc["blocks"]) {
    if (b["name"] == name) return b;
  }
  throw std::runtime_error("no block " + name);
}

// Expects loading `text` to fail naming `entry`, with `fragment` in the message.
void expect_rejected(const std::string& text, const std::string& entry, const std::string& fragment) {
  try {
    load_model_from_string(text, "test.json");
    ADD_FAILURE() << "accepted; expected an error about `" << entry << "`";
  } catch (const DataError& e) {
    EXPECT_EQ(e.entry(), entry) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test.json"), std::string::npos) << e.what();
    if (!entry.empty()) {
      EXPECT_NE(std::string(e.what()).find(entry), std::string::npos) << e.what();
    }
  }
}
void expect_rejected(const std::function<void(json&)>& edit, const std::string& entry, const std::string& fragment) {
  json doc = mini();
  edit(doc);
  expect_rejected(doc.dump(), entry, fragment);
}

TEST(SkeletonValidation, TheMiniSkeletonLoads) {
  const auto m = load_model_from_string(kMini);
  EXPECT_EQ(m.bone_count(), 3);
  EXPECT_EQ(m.dof_count(), 4);
  EXPECT_EQ(m.site_count(), 1);
  using zebc::skeleton::BoneId;
  EXPECT_EQ(m.bone_parent.items(), (std::vector<BoneId>{BoneId(), BoneId{0}, BoneId{1}}));
}

TEST(SkeletonValidation, BadJson) {
  expect_rejected(R"({"format": "zebc-skeleton", "blocks": [)", "", "invalid JSON");
  expect_rejected("", "", "invalid JSON");
  expect_rejected("[1, 2]", "", "must be a JSON object");
}

TEST(SkeletonValidation, WrongFormatOrVersion) {
  expect_rejected([](json& d) { d["format"] = "bvh"; }, "", "format");
  expect_rejected([](json& d) { d["version"] = 7; }, "", "version");
  expect_rejected([](json& d) { d["unit"]["centimetres"] = -1; }, "unit", "positive");
}

TEST(SkeletonValidation, UnknownParent) {
  expect_rejected([](json& d) { block(d, "c")["parent"] = "nowhere"; }, "c", "unknown parent `nowhere`");
}

TEST(SkeletonValidation, ContainmentCycle) {
  expect_rejected([](json& d) {
    d["blocks"].push_back({{"name", "p"}, {"parent", "q"}, {"entry", "q"}});
    d["blocks"].push_back({{"name", "q"}, {"parent", "p"}, {"entry", "p"}});
  }, "p", "cycle");
}

TEST(SkeletonValidation, NoRootOrTwoRoots) {
  expect_rejected([](json& d) { block(d, "body")["parent"] = "a"; }, "", "no root block");
  expect_rejected([](json& d) { block(d, "g")["parent"] = nullptr; }, "g", "second root");
}

TEST(SkeletonValidation, NonTerminalWithoutEntryOrExit) {
  expect_rejected([](json& d) {
    block(d, "g").erase("entry");
    block(d, "g").erase("exit");
  }, "g", "must name an entry or an exit");
}

TEST(SkeletonValidation, EntryThatIsNotASubBlock) {
  expect_rejected([](json& d) { block(d, "g")["entry"] = "a"; }, "g", "not one of its sub-blocks");
  expect_rejected([](json& d) { block(d, "g")["exit"] = "zzz"; }, "g", "not a known block");
}

TEST(SkeletonValidation, ConnectionsMustStayAmongSiblingsAndFormATree) {
  expect_rejected([](json& d) { block(d, "a")["connections"] = {"c"}; }, "a", "not a sibling");
  expect_rejected([](json& d) { block(d, "c")["connections"] = {"c"}; }, "c", "already has the antecedent");
  expect_rejected([](json& d) { block(d, "b").erase("connections"); }, "c", "cannot be reached");
  expect_rejected([](json& d) {
    block(d, "g").erase("exit");
    d["blocks"].push_back({{"name", "z"}, {"parent", "body"}, {"bone", block(d, "a")["bone"]}});
    block(d, "g")["connections"] = {"z"};
  }, "g", "no exit");
}

TEST(SkeletonValidation, ConnectionCycle) {
  expect_rejected([](json& d) { block(d, "c")["connections"] = {"b"}; }, "b", "cycle");
  expect_rejected([](json& d) {
    d["blocks"].push_back({{"name", "d"}, {"parent", "g"}, {"connections", {"e"}}, {"bone", block(d, "c")["bone"]}});
    d["blocks"].push_back({{"name", "e"}, {"parent", "g"}, {"connections", {"d"}}, {"bone", block(d, "c")["bone"]}});
  }, "d", "cycle");
}

TEST(SkeletonValidation, TerminalWithoutBoneAndGroupWithBone) {
  expect_rejected([](json& d) { block(d, "c").erase("bone"); }, "c", "neither sub-blocks nor a `bone`");
  expect_rejected([](json& d) { block(d, "g")["bone"] = block(d, "c")["bone"]; }, "g", "sub-blocks and a `bone`");
}

TEST(SkeletonValidation, MinGreaterThanMax) {
  expect_rejected([](json& d) { block(d, "b")["bone"]["dofs"][0]["min"] = 95; }, "b.flexion", "min 95 > max 90");
}

TEST(SkeletonValidation, BadDofs) {
  expect_rejected([](json& d) { block(d, "b")["bone"]["dofs"][1]["axis"] = "w"; }, "b.abduction", "axis");
  expect_rejected([](json& d) { block(d, "b")["bone"]["dofs"][1]["axis"] = "z"; }, "b.abduction", "second DOF");
  expect_rejected([](json& d) { block(d, "b")["bone"]["dofs"][1]["name"] = "flexion"; }, "b.flexion", "duplicate DOF");
  expect_rejected([](json& d) { block(d, "b")["bone"]["dofs"][1]["sign"] = 2; }, "b.abduction", "sign");
  expect_rejected([](json& d) { block(d, "b")["bone"]["dofs"][1]["max"] = "many"; }, "b.abduction", "number");
}

TEST(SkeletonValidation, BadFrame) {
  expect_rejected([](json& d) { block(d, "b")["bone"]["frame"]["z"] = {0, 1, 0}; }, "b", "orthogonal");
  expect_rejected([](json& d) { block(d, "b")["bone"]["offset"] = {0, 1}; }, "b", "3 numbers");
}

TEST(SkeletonValidation, SiteOnUnknownBone) {
  expect_rejected([](json& d) { d["vocabulary"]["sites"]["TIP"]["forms"][0]["bone"] = "tail"; }, "TIP",
                  "unknown bone `tail`");
  expect_rejected([](json& d) {
    d["vocabulary"]["sites"]["PA"] = {{"forms", {{{"args", "hand"}, {"sides", {{"l", {{"bone", "wing"}, {"offset", {0, 0, 0}}}}}}}}}};
  }, "PA(l)", "unknown bone `wing`");
}

TEST(SkeletonValidation, BadSiteForms) {
  expect_rejected([](json& d) { d["vocabulary"]["sites"]["TIP"]["forms"][0]["args"] = "two hands"; }, "TIP", "args");
  expect_rejected([](json& d) {
    d["vocabulary"]["sites"]["X_KN"] = {{"forms", {{{"args", "hand_phalanx"}, {"phalanx", {{"min", 1}, {"max", 3}}},
                                                    {"sides", {{"l", json::array()}}}}}}};
  }, "X_KN", "must list 3 phalanges");
  expect_rejected([](json& d) {
    d["vocabulary"]["sites"]["TIP"]["forms"].push_back(d["vocabulary"]["sites"]["TIP"]["forms"][0]);
  }, "TIP", "two forms with the same arguments");
  expect_rejected([](json& d) {
    d["vocabulary"]["bones"]["finger"]["forms"][0] = {{"args", "hand_phalanx"}, {"phalanx", {{"min", 0}, {"max", 3}}}};
  }, "finger", "1 <= min <= max");
}

// The language (frontend/vocabulary) and the model read the names and forms
// of the vocabulary with one reader: what one refuses, the other refuses.
TEST(SkeletonValidation, TheLanguageAndTheModelRefuseTheSameVocabulary) {
  json doc = mini();
  doc["vocabulary"]["sites"]["TIP"]["forms"][0]["args"] = "two hands";
  std::string language_error;
  try {
    zebc::vocabulary::Vocabulary::parse(doc.dump());
    ADD_FAILURE() << "the language accepted the vocabulary";
  } catch (const DataError& e) {
    language_error = e.what();
  }
  try {
    load_model_from_string(doc.dump(), "test.json");
    ADD_FAILURE() << "the model accepted what the language refuses: " << language_error;
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(language_error), std::string::npos) << e.what();
  }
}

TEST(SkeletonValidation, DuplicateNames) {
  expect_rejected([](json& d) { d["blocks"].push_back(block(d, "c")); }, "c", "duplicate block name");
  // A repeated key in a JSON object (two sites called TIP) is caught at parse time.
  std::string text = kMini;
  const std::string site = R"("TIP": {"forms": [{"args": "none", "bone": "c", "offset": [0, 1, 0]}]})";
  text.replace(text.find(site), site.size(), site + ", " + site);
  expect_rejected(text, "TIP", "duplicate name `TIP`");
}

TEST(SkeletonValidation, BadDependencies) {
  expect_rejected([](json& d) { d["dynamic_ranges"][0]["driver"] = "b.twist"; }, "b.abduction", "unknown DOF `b.twist`");
  expect_rejected([](json& d) { d["dynamic_ranges"][0]["driver"] = "c.flexion"; }, "b.abduction", "downstream");
  expect_rejected([](json& d) { d["dynamic_ranges"][0]["max"] = {20, -5}; }, "b.abduction", "min > max");
  expect_rejected([](json& d) { d["distributions"][0]["kind"] = "magic"; }, "bc", "unknown `kind`");
  expect_rejected([](json& d) { d["distributions"][0]["ratio"] = 0; }, "bc", "ratio");
  expect_rejected([](json& d) { d["distributions"].push_back(d["distributions"][0]); }, "bc", "duplicate distribution");
  expect_rejected([](json& d) {
    d["distributions"].push_back({{"name", "w"}, {"kind", "weights"},
                                  {"targets", {{{"dof", "a.flexion"}, {"weight", 0.5}}, {{"dof", "b.flexion"}, {"weight", 0.2}}}}});
  }, "w", "sum to 0.7");
}

}  // namespace

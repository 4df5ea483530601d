// Shared by the solver tests: the KDL arm (bench/kdl/arm9.json), random
// postures within the ranges, and problems built from the forward kinematics
// of a known posture.
#pragma once

#include <string>

#include "backend/dependencies/joint_dependencies.h"
#include "backend/kinematics/forward_kinematics.h"
#include "backend/skeleton/load.h"
#include "backend/solver/random_stream.h"
#include "backend/solver/solve.h"
#include "skeleton_fixture.h"

namespace zebc::testing {

// A sign no arm meets as written, the index along the back of its own palm
// (a joint held on its limit by the constraint), for the tests of the
// solving diagnostics.
inline constexpr const char* kBentBackSign =
    "SEQUENCE \"bent_back\"\n"
    "  KEY_POSTURE(0) {\n"
    "    Orient DIR!index(s, 1)   along\n"
    "           -NRM!palm(s)\n"
    "  }\n"
    "End \"bent_back\"\n";

inline const skeleton::Model& kdl_arm() {
  static const skeleton::Model model = skeleton::load_model(std::string(ZEBC_SOURCE_DIR) + "/bench/kdl/arm9.json");
  return model;
}

inline skeleton::BoneAxes bone_axes(const skeleton::Model& m, const std::string& name) {
  auto v = skeleton::find_bone_vector(m, name);
  if (!v) throw std::runtime_error("no bone vector " + name);
  return *v;
}

// Every DOF uniform in its range, then the dependencies.
inline skeleton::Posture random_posture(const skeleton::Model& m, std::uint64_t seed) {
  solver::RandomStream rng(seed);
  skeleton::Posture q(m.dof_count());
  for (zebc::skeleton::DofId k : m.dofs.ids()) {
    q[k.index] = rng.uniform(m.dofs[k].min_deg, m.dofs[k].max_deg);
  }
  dependencies::apply_all_dependencies(m, q);
  return q;
}

// Targets read off the kinematics of `known`: where its sites are, where its
// bone vectors point.
struct KnownPosture {
  const skeleton::Model& model;
  kinematics::Data data;
  KnownPosture(const skeleton::Model& m, const skeleton::Posture& q) : model(m), data(m) {
    kinematics::forward_kinematics(m, data, q);
  }
  solver::Constraint place(const std::string& site) const {
    const skeleton::SiteId id = site_id(model, site);
    return solver::place(model, id, solver::Target::fixed(kinematics::site_position(model, data, id)), site);
  }
  solver::Constraint along_dir(const std::string& vector) const {
    const skeleton::BoneAxes v = bone_axes(model, vector);
    return solver::orient_along(solver::Subject::direction(v),
                                solver::Target::fixed(kinematics::bone_direction(data, v)), "DIR!" + vector);
  }
  solver::Constraint along_nrm(const std::string& vector) const {
    const skeleton::BoneAxes v = bone_axes(model, vector);
    return solver::orient_along(solver::Subject::normal(v), solver::Target::fixed(kinematics::bone_normal(data, v)),
                                "NRM!" + vector);
  }
};

}  // namespace zebc::testing

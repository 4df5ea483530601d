// Reading the joint dependencies and the thumb complexes, then indexing them
// per DOF for apply_dependencies.
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "backend/skeleton/load_steps.h"
#include "frontend/source/data_error.h"

namespace zebc::skeleton::load_steps {
namespace {

using json_reader::Reader;

DofId dof_named(const Model& m, const Reader& r, const char* key) {
  const std::string name = r.string(key);
  auto id = find_dof(m, name);
  if (!id) r.fail(fmt::format("unknown DOF `{}` in field `{}`", name, key));
  return *id;
}

std::pair<double, double> pair_of(const Reader& r, const char* key) {
  const Json& v = r.get(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    r.fail(fmt::format("field `{}` must be an array of 2 numbers", key));
  }
  return {v[0].get<double>(), v[1].get<double>()};
}

void read_dynamic_ranges(const Json& list, const std::string& source, Model& m) {
  for (const Json& item : list) {
    json_reader::require_object(item, source, "", "a dynamic range");
    Reader first(item, source, "", "a dynamic range");
    const std::string dof_name = first.string("dof");
    Reader r(item, source, dof_name, fmt::format("dynamic range on `{}`", dof_name));
    DynamicRange d;
    d.dof = dof_named(m, r, "dof");
    d.driver = dof_named(m, r, "driver");
    if (d.driver == d.dof) r.fail("a DOF cannot drive its own range");
    // Thesis II.4.2: the driver's block is not downstream of the bounded DOF.
    const BoneId bounded = m.dof(d.dof).bone, driver = m.dof(d.driver).bone;
    if (driver != bounded && is_ancestor_or_self(m, bounded, driver)) {
      r.fail(fmt::format("its driver `{}` is downstream of it", m.dof(d.driver).name));
    }
    std::tie(d.driver_lo, d.driver_hi) = pair_of(r, "driver_range");
    std::tie(d.min_at_lo, d.min_at_hi) = pair_of(r, "min");
    std::tie(d.max_at_lo, d.max_at_hi) = pair_of(r, "max");
    if (!(d.driver_lo < d.driver_hi)) r.fail("`driver_range` must be increasing");
    if (d.min_at_lo > d.max_at_lo || d.min_at_hi > d.max_at_hi) r.fail("min > max at an end of the driver range");
    m.dynamic_ranges.push_back(d);
  }
}

void read_distributions(const Json& list, const std::string& source, Model& m) {
  std::set<std::string> names;
  for (const Json& item : list) {
    json_reader::require_object(item, source, "", "a distribution");
    Reader first(item, source, "", "a distribution");
    const std::string name = first.string("name");
    Reader r(item, source, name, fmt::format("distribution `{}`", name));
    if (!names.insert(name).second) r.fail("duplicate distribution name");
    Distribution d;
    d.name = name;
    const std::string kind = r.string("kind");
    if (kind == "ratio") {
      d.kind = Distribution::Kind::ratio;
      d.dofs = {dof_named(m, r, "source"), dof_named(m, r, "target")};
      d.weights = {r.number("ratio")};
      if (d.weights[0] == 0) r.fail("`ratio` must not be 0 (it has to be inverted)");
    } else if (kind == "badler_shoulder") {
      d.kind = Distribution::Kind::badler_shoulder;
      d.dofs = {dof_named(m, r, "clavicle_elevation"), dof_named(m, r, "clavicle_antepulsion"),
                dof_named(m, r, "shoulder_elevation"), dof_named(m, r, "shoulder_antepulsion")};
    } else if (kind == "weights") {
      d.kind = Distribution::Kind::weights;
      double sum = 0;
      for (const Json& t : r.array("targets")) {
        json_reader::require_object(t, source, name, r.what() + " target");
        Reader target(t, source, name, r.what() + " target");
        d.dofs.push_back(dof_named(m, target, "dof"));
        d.weights.push_back(target.number("weight"));
        sum += d.weights.back();
      }
      if (d.dofs.empty()) r.fail("`targets` is empty");
      if (std::abs(sum - 1.0) > 1e-6) r.fail(fmt::format("the weights sum to {}, not 1", sum));
    } else {
      r.fail(fmt::format("unknown `kind` \"{}\" (ratio, badler_shoulder, weights)", kind));
    }
    std::set<int> distinct;
    for (DofId id : d.dofs) {
      if (!distinct.insert(id.index).second) r.fail(fmt::format("DOF `{}` appears twice", m.dof(id).name));
    }
    m.distributions.push_back(std::move(d));
  }
}

void read_thumbs(const Json& list, const std::string& source, Model& m) {
  for (const Json& item : list) {
    json_reader::require_object(item, source, "", "a thumb CMC complex");
    Reader first(item, source, "", "a thumb CMC complex");
    const std::string block = first.string("block");
    Reader r(item, source, block, fmt::format("thumb CMC complex `{}`", block));
    ThumbCmc t;
    const std::string side = r.string("side");
    if (side != "l" && side != "r") r.fail("field `side` must be \"l\" or \"r\"");
    t.side = side == "l" ? Side::Left : Side::Right;
    auto b = find_block(m, block);
    if (!b) r.fail(fmt::format("unknown block `{}`", block));
    t.block = *b;
    auto bone = [&](const char* key) {
      const std::string name = r.string(key);
      auto id = find_bone(m, name);
      if (!id) r.fail(fmt::format("unknown bone `{}` in field `{}`", name, key));
      return *id;
    };
    t.scaphoid = bone("scaphoid");
    t.trapezium = bone("trapezium");
    t.metacarpal = bone("metacarpal");
    t.opposition = dof_named(m, r, "opposition");
    t.flexion = dof_named(m, r, "flexion");
    t.axis_angle_deg = r.number_or("axis_angle_deg", 9.0);
    if (m.dof(t.opposition).bone != t.scaphoid || m.dof(t.opposition).axis != Axis::x) {
      r.fail("`opposition` must be the scaphoid's x DOF");
    }
    if (m.dof(t.flexion).bone != t.scaphoid || m.dof(t.flexion).axis != Axis::z) {
      r.fail("`flexion` must be the scaphoid's z DOF");
    }
    if (!m.bone_dofs[t.trapezium].empty()) {
      r.fail("the trapezium must be fixed (no DOF)");
    }
    if (m.parent(t.trapezium) != t.scaphoid || m.parent(t.metacarpal) != t.trapezium) {
      r.fail("the chain must be scaphoid -> trapezium -> metacarpal");
    }
    m.thumbs.push_back(t);
  }
}

}  // namespace

void read_dependencies(const Json& doc, const std::string& source, Model& m) {
  Reader top(doc, source, "", "the skeleton file");
  if (top.has("dynamic_ranges")) read_dynamic_ranges(top.array("dynamic_ranges"), source, m);
  if (top.has("distributions")) read_distributions(top.array("distributions"), source, m);
  if (top.has("thumb_cmc")) read_thumbs(top.array("thumb_cmc"), source, m);

  const std::size_t n = m.dofs.size();
  m.ranges_driven_by.assign(n, {});
  m.range_of_dof.assign(n, {});
  m.distributions_of.assign(n, {});
  for (RangeId r : m.dynamic_ranges.ids()) {
    m.ranges_driven_by[m.dynamic_ranges[r].driver].push_back(r);
    m.range_of_dof[m.dynamic_ranges[r].dof].push_back(r);
  }
  for (DistributionId i : m.distributions.ids()) {
    for (DofId d : m.distributions[i].dofs) m.distributions_of[d].push_back(i);
  }
}

}  // namespace zebc::skeleton::load_steps

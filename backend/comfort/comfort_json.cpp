#include "backend/comfort/comfort_json.h"

#include <cmath>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace zebc::comfort {
namespace {

using nlohmann::json;

// A tiny JSON emitter with a fixed layout, so that the same model gives the
// same bytes on every run and every build. Objects are std::map (sorted keys).
struct Value;
using Object = std::map<std::string, Value>;

struct Value {
  enum class Kind { Text, Integer, Real, Object, Integers, Reals, List } kind = Kind::Text;
  std::string text;
  long long integer = 0;
  double real = 0;
  Object object;
  std::vector<long long> integers;
  std::vector<double> reals;
  std::vector<Value> list;
};

Value text(std::string s) { Value v; v.kind = Value::Kind::Text; v.text = std::move(s); return v; }
Value integer(long long i) { Value v; v.kind = Value::Kind::Integer; v.integer = i; return v; }
Value real(double d) { Value v; v.kind = Value::Kind::Real; v.real = d; return v; }
Value object(Object o) { Value v; v.kind = Value::Kind::Object; v.object = std::move(o); return v; }

std::string format_real(double d) {
  std::string s = fmt::format("{:.6f}", d);
  if (s == "-0.000000") s = "0.000000";  // no signed zeros in the file
  return s;
}

void emit(const Value& v, int depth, std::string& out) {
  const std::string pad(static_cast<std::size_t>(2 * (depth + 1)), ' ');
  const std::string close_pad(static_cast<std::size_t>(2 * depth), ' ');
  auto wrapped = [&](std::size_t n, auto&& item) {
    if (n == 0) { out += "[]"; return; }
    out += "[\n";
    for (std::size_t i = 0; i < n; ++i) {
      if (i % 10 == 0) out += pad;
      out += item(i);
      if (i + 1 < n) out += (i % 10 == 9) ? ",\n" : ", ";
    }
    out += "\n" + close_pad + "]";
  };
  switch (v.kind) {
    case Value::Kind::Text: out += json(v.text).dump(); break;
    case Value::Kind::Integer: out += std::to_string(v.integer); break;
    case Value::Kind::Real: out += format_real(v.real); break;
    case Value::Kind::Integers:
      wrapped(v.integers.size(), [&](std::size_t i) { return std::to_string(v.integers[i]); });
      break;
    case Value::Kind::Reals:
      wrapped(v.reals.size(), [&](std::size_t i) { return format_real(v.reals[i]); });
      break;
    case Value::Kind::Object: {
      out += "{\n";
      std::size_t i = 0;
      for (const auto& [k, item] : v.object) {
        out += pad + json(k).dump() + ": ";
        emit(item, depth + 1, out);
        out += (++i < v.object.size()) ? ",\n" : "\n";
      }
      out += close_pad + "}";
      break;
    }
    case Value::Kind::List: {
      out += "[\n";
      for (std::size_t i = 0; i < v.list.size(); ++i) {
        out += pad;
        emit(v.list[i], depth + 1, out);
        out += (i + 1 < v.list.size()) ? ",\n" : "\n";
      }
      out += close_pad + "]";
      break;
    }
  }
}

Value summary_value(const SampleSummary& s) {
  return object({{"count", integer(static_cast<long long>(s.count))},
                 {"mean", real(s.mean)}, {"stddev", real(s.stddev)},
                 {"min", real(s.min)}, {"max", real(s.max)},
                 {"q01", real(s.q01)}, {"q05", real(s.q05)}, {"q25", real(s.q25)},
                 {"q50", real(s.q50)}, {"q75", real(s.q75)}, {"q95", real(s.q95)},
                 {"q99", real(s.q99)}});
}

Value dof_value(const DofDensity& d) {
  Value hist;
  hist.kind = Value::Kind::Integers;
  hist.integers.assign(d.histogram.begin(), d.histogram.end());
  Value comfort;
  comfort.kind = Value::Kind::Reals;
  comfort.reals = d.comfort;
  return object({{"dof", text(d.dof)},
                 {"variable", text(d.variable)},
                 {"bandwidth_deg", real(d.bandwidth)},
                 {"peak_density_per_deg", real(d.peak_density)},
                 {"peak_deg", real(d.peak_angle)},
                 {"grid", object({{"first_bin", integer(d.grid.first)},
                                  {"bin_deg", real(d.grid.step)},
                                  {"bins", integer(static_cast<long long>(d.grid.count))},
                                  {"start_deg", real(d.grid.start())}})},
                 {"summary", summary_value(d.summary)},
                 {"histogram", hist},
                 {"comfort", comfort}});
}

// Reading -----------------------------------------------------------------

struct Bad {
  std::string message;
};

const json& field(const json& o, const char* key, const std::string& where) {
  if (!o.is_object() || !o.contains(key)) throw Bad{fmt::format("{}: missing `{}`", where, key)};
  return o.at(key);
}
double number(const json& o, const char* key, const std::string& where) {
  const json& v = field(o, key, where);
  if (!v.is_number()) throw Bad{fmt::format("{}: `{}` must be a number", where, key)};
  double d = v.get<double>();
  if (!std::isfinite(d)) throw Bad{fmt::format("{}: `{}` must be finite", where, key)};
  return d;
}
std::string string(const json& o, const char* key, const std::string& where) {
  const json& v = field(o, key, where);
  if (!v.is_string()) throw Bad{fmt::format("{}: `{}` must be a string", where, key)};
  return v.get<std::string>();
}
long long whole(const json& o, const char* key, const std::string& where) {
  const json& v = field(o, key, where);
  if (!v.is_number_integer()) throw Bad{fmt::format("{}: `{}` must be an integer", where, key)};
  return v.get<long long>();
}

SampleSummary read_summary(const json& s, const std::string& where) {
  SampleSummary r;
  long long c = whole(s, "count", where);
  if (c < 0) throw Bad{where + ": negative count"};
  r.count = static_cast<std::size_t>(c);
  r.mean = number(s, "mean", where);
  r.stddev = number(s, "stddev", where);
  r.min = number(s, "min", where);
  r.max = number(s, "max", where);
  r.q01 = number(s, "q01", where);
  r.q05 = number(s, "q05", where);
  r.q25 = number(s, "q25", where);
  r.q50 = number(s, "q50", where);
  r.q75 = number(s, "q75", where);
  r.q95 = number(s, "q95", where);
  r.q99 = number(s, "q99", where);
  return r;
}

DofDensity read_dof(const json& j, std::size_t index) {
  std::string where = fmt::format("dofs[{}]", index);
  DofDensity d;
  d.dof = string(j, "dof", where);
  where = fmt::format("dof `{}`", d.dof);
  d.variable = string(j, "variable", where);
  d.bandwidth = number(j, "bandwidth_deg", where);
  d.peak_density = number(j, "peak_density_per_deg", where);
  d.peak_angle = number(j, "peak_deg", where);
  const json& g = field(j, "grid", where);
  d.grid.first = whole(g, "first_bin", where + " grid");
  d.grid.step = number(g, "bin_deg", where + " grid");
  long long bins = whole(g, "bins", where + " grid");
  if (!(d.grid.step > 0) || bins <= 0 || bins > 100000000)
    throw Bad{where + ": the grid needs a positive bin width and bin count"};
  d.grid.count = static_cast<std::size_t>(bins);
  d.summary = read_summary(field(j, "summary", where), where + " summary");
  const json& hist = field(j, "histogram", where);
  const json& comfort = field(j, "comfort", where);
  if (!hist.is_array() || !comfort.is_array() || hist.size() != d.grid.count || comfort.size() != d.grid.count)
    throw Bad{fmt::format("{}: `histogram` and `comfort` must be arrays of {} values", where, d.grid.count)};
  d.histogram.reserve(d.grid.count);
  for (const auto& v : hist) {
    if (!v.is_number_unsigned()) throw Bad{where + ": histogram counts must be non-negative integers"};
    d.histogram.push_back(v.get<std::uint32_t>());
  }
  d.comfort.reserve(d.grid.count);
  for (const auto& v : comfort) {
    if (!v.is_number()) throw Bad{where + ": comfort values must be numbers"};
    double c = v.get<double>();
    if (!(c >= 0 && c <= 1)) throw Bad{where + ": comfort values must lie in [0, 1]"};
    d.comfort.push_back(c);
  }
  return d;
}

}  // namespace

std::string write_comfort_json(const ComfortModel& model) {
  const Provenance& p = model.provenance;
  Value takes;
  takes.kind = Value::Kind::List;
  for (const auto& t : p.takes)
    takes.list.push_back(object({{"file", text(t.file)},
                                 {"frames", integer(static_cast<long long>(t.frames))},
                                 {"frames_used", integer(static_cast<long long>(t.used))},
                                 {"t_pose_dropped", text(t.t_pose_dropped ? "yes" : "no")}}));
  Value dofs;
  dofs.kind = Value::Kind::List;
  for (const auto& d : model.dofs) dofs.list.push_back(dof_value(d));
  Value root = object({
      {"format", text("zebc-comfort")},
      {"format_version", integer(kComfortFormatVersion)},
      {"provenance", object({{"tool", text(p.tool)},
                             {"data", text(p.data)},
                             {"takes", takes},
                             {"frames", integer(static_cast<long long>(p.frames))},
                             {"calibration", text(p.calibration)},
                             {"kernel", text(p.kernel)},
                             {"bandwidth_rule", text(p.bandwidth_rule)},
                             {"bin_deg", real(p.bin_degrees)},
                             {"comfort_floor", real(kComfortFloor)},
                             {"retarget", object({{"unconverged_frames", integer(static_cast<long long>(p.unconverged_frames))},
                                                  {"hinge_correction_left_deg", real(p.hinge_correction_deg[0])},
                                                  {"hinge_correction_right_deg", real(p.hinge_correction_deg[1])},
                                                  {"elbow_off_hinge_mean_deg", real(p.elbow_off_hinge_mean_deg)}})}})},
      {"dofs", dofs},
  });
  std::string out;
  emit(root, 0, out);
  out += "\n";
  return out;
}

ComfortModel read_comfort_json(std::string_view text_in) {
  try {
    json j = json::parse(text_in.begin(), text_in.end());
    if (string(j, "format", "the file") != "zebc-comfort") throw Bad{"not a zebc comfort file (`format`)"};
    if (whole(j, "format_version", "the file") != kComfortFormatVersion)
      throw Bad{fmt::format("unsupported format_version (this zebc reads {})", kComfortFormatVersion)};
    ComfortModel m;
    const json& p = field(j, "provenance", "the file");
    m.provenance.tool = string(p, "tool", "provenance");
    m.provenance.data = string(p, "data", "provenance");
    m.provenance.calibration = string(p, "calibration", "provenance");
    m.provenance.kernel = string(p, "kernel", "provenance");
    m.provenance.bandwidth_rule = string(p, "bandwidth_rule", "provenance");
    m.provenance.bin_degrees = number(p, "bin_deg", "provenance");
    m.provenance.frames = static_cast<std::size_t>(whole(p, "frames", "provenance"));
    const json& rt = field(p, "retarget", "provenance");
    m.provenance.unconverged_frames = static_cast<std::size_t>(whole(rt, "unconverged_frames", "provenance retarget"));
    m.provenance.hinge_correction_deg[0] = number(rt, "hinge_correction_left_deg", "provenance retarget");
    m.provenance.hinge_correction_deg[1] = number(rt, "hinge_correction_right_deg", "provenance retarget");
    m.provenance.elbow_off_hinge_mean_deg = number(rt, "elbow_off_hinge_mean_deg", "provenance retarget");
    const json& takes = field(p, "takes", "provenance");
    if (!takes.is_array()) throw Bad{"provenance: `takes` must be an array"};
    for (const auto& t : takes) {
      TakeRecord rec;
      rec.file = string(t, "file", "take");
      rec.frames = static_cast<std::size_t>(whole(t, "frames", "take " + rec.file));
      rec.used = static_cast<std::size_t>(whole(t, "frames_used", "take " + rec.file));
      rec.t_pose_dropped = string(t, "t_pose_dropped", "take " + rec.file) == "yes";
      m.provenance.takes.push_back(rec);
    }
    const json& dofs = field(j, "dofs", "the file");
    if (!dofs.is_array()) throw Bad{"`dofs` must be an array"};
    for (std::size_t i = 0; i < dofs.size(); ++i) {
      m.dofs.push_back(read_dof(dofs[i], i));
      for (std::size_t k = 0; k + 1 < m.dofs.size(); ++k)
        if (m.dofs[k].dof == m.dofs.back().dof) throw Bad{fmt::format("dof `{}` appears twice", m.dofs.back().dof)};
    }
    return m;
  } catch (const Bad& b) {
    throw DataError("", b.message);
  } catch (const json::exception& e) {
    throw DataError("", fmt::format("invalid JSON: {}", e.what()));
  }
}

}  // namespace zebc::comfort

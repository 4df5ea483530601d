// The animations a `zebc compile --frames` JSON output carries
// (view_data.h), for `zebc view --compare` of outputs made elsewhere.
#include <fmt/format.h>

#include "backend/viewer/view_data.h"

namespace zebc::viewer {
namespace {

using nlohmann::json;

// The model's DOF index of each of the output's DOF names.
std::vector<Eigen::Index> dof_columns(const skeleton::Model& model, const json& names, const std::string& sign) {
  std::vector<Eigen::Index> out;
  for (const json& n : names) {
    const std::string name = n.get<std::string>();
    const std::optional<skeleton::DofId> found = skeleton::find_dof(model, name);
    if (!found) throw ViewError(fmt::format("sign `{}`: the DOF `{}` is not one of this skeleton's", sign, name));
    out.push_back(static_cast<Eigen::Index>(found->index));
  }
  return out;
}

animation::Animation sign_animation(const skeleton::Model& model, const json& sign) {
  const std::string name = sign.contains("name") && sign["name"].is_string() ? sign["name"].get<std::string>() : "?";
  if (!sign.contains("animation"))
    throw ViewError(fmt::format("sign `{}` has no frames: write the JSON output with `zebc compile --frames`", name));
  const json& a = sign.at("animation");
  const std::vector<Eigen::Index> columns = dof_columns(model, a.at("dofs"), name);
  animation::Animation out;
  out.fps = a.at("fps").get<double>();
  out.frame_time_s = a.at("frame_time_s").get<double>();
  for (const json& f : a.at("frames")) {
    animation::Frame frame;
    frame.time_s = f.at("time_s").get<double>();
    frame.posture = skeleton::rest_posture(model);
    const json& angles = f.at("angles");
    if (angles.size() != columns.size()) throw ViewError(fmt::format("sign `{}`: a frame without every DOF", name));
    for (std::size_t d = 0; d < columns.size(); ++d) frame.posture[columns[d]] = angles[d].get<double>();
    out.frames.push_back(std::move(frame));
  }
  if (out.frames.empty()) throw ViewError(fmt::format("sign `{}` has no frames", name));
  return out;
}

}  // namespace

std::vector<animation::Animation> animations_of_output(const skeleton::Model& model, const json& output) {
  if (output.value("format", "") != "zebc-output")
    throw ViewError("not a `zebc compile` JSON output (its `format` is not \"zebc-output\")");
  std::vector<animation::Animation> out;
  for (const json& sign : output.at("signs")) out.push_back(sign_animation(model, sign));
  return out;
}

}  // namespace zebc::viewer

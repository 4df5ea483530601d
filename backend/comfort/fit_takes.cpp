#include "backend/comfort/fit_takes.h"

#include <algorithm>

#include <fmt/format.h>

namespace zebc::comfort {

bool TakeExclusion::excludes(const std::string& file) const {
  return std::any_of(prefixes.begin(), prefixes.end(),
                     [&](const std::string& p) { return file.compare(0, p.size(), p) == 0; });
}

FitReport fit_comfort_model(const skeleton::Model& skeleton, const std::filesystem::path& data_dir,
                            const std::string& tool, const TakeExclusion& exclude) {
  return fit_comfort_model(skeleton, retarget_takes(skeleton, data_dir), tool, exclude);
}

FitReport fit_comfort_model(const skeleton::Model& skeleton, const RetargetedTakes& takes, const std::string& tool,
                            const TakeExclusion& exclude) {
  FitReport report;
  report.hinge_correction_deg = takes.hinge_correction_deg;
  const auto& variables = comfort_variables();
  std::vector<skeleton::DofId> dof_ids;
  for (const auto& v : variables) {
    auto id = skeleton::find_dof(skeleton, v.dof);
    if (!id) throw DataError("", fmt::format("error: the skeleton has no DOF `{}`", v.dof));
    dof_ids.push_back(*id);
  }
  std::vector<std::vector<double>> samples(variables.size());
  ComfortModel model;
  for (const RetargetedTake& t : takes.takes) {
    if (exclude.excludes(t.file)) continue;
    for (const skeleton::Posture& posture : t.postures)
      for (std::size_t k = 0; k < dof_ids.size(); ++k) samples[k].push_back(posture[dof_ids[k].index]);
    model.provenance.frames += t.postures.size();
    model.provenance.takes.push_back({t.file, t.frames, t.postures.size(), t.t_pose_dropped});
    add_stats(report.stats, t.stats);
  }
  if (model.provenance.frames == 0) throw DataError("", fmt::format("{}: error: no frame to fit", takes.data));
  Provenance& p = model.provenance;
  p.tool = tool;
  p.unconverged_frames = report.stats.unconverged;
  p.hinge_correction_deg[0] = report.hinge_correction_deg[0];
  p.hinge_correction_deg[1] = report.hinge_correction_deg[1];
  p.elbow_off_hinge_mean_deg =
      report.stats.elbow_residual_sum / (2.0 * static_cast<double>(std::max<std::size_t>(report.stats.frames, 1)));
  p.data = takes.data;
  p.calibration = takes.calibration;
  for (std::size_t k = 0; k < variables.size(); ++k)
    model.dofs.push_back(fit_dof(variables[k].dof, variables[k].variable, samples[k], p.bin_degrees));
  report.model = std::move(model);
  return report;
}

}  // namespace zebc::comfort

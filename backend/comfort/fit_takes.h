// The comfort fit over a folder of CC_Base takes: retarget every frame to our
// DOFs (retarget_takes.h) and fit the 23 densities. For cross-validation
// (bench/mocap_realism.cpp) the fit can leave out some takes, e.g. every
// take of one subject; the retargeting's calibration (the conversion's
// T-pose and the rig's elbow hinge, both properties of the rig that every
// take shares) still reads all of them, only the densities leave them out.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "backend/comfort/comfort_model.h"
#include "backend/comfort/retarget.h"
#include "backend/comfort/retarget_takes.h"
#include "backend/skeleton/model.h"
#include "frontend/source/data_error.h"

namespace zebc::comfort {

struct FitReport {
  ComfortModel model;
  RetargetStats stats;                // the frames that entered the fit
  std::array<double, 2> hinge_correction_deg = {0, 0};  // humerus twist from the elbow hinge, per side
};

// The takes a fit leaves out: those whose file name starts with one of
// `prefixes` (the CMU takes are named by subject: "001_" is subject 1).
struct TakeExclusion {
  std::vector<std::string> prefixes;
  bool excludes(const std::string& file) const;
};

// `tool` is recorded in the provenance, e.g. "zebc comfort-fit 0.1.0".
// Takes that cannot be used, a skeleton without a comfort DOF, or no frame
// left to fit throw DataError ("file:line: error: message" style).
// Excluded takes are absent from the provenance and the densities.
FitReport fit_comfort_model(const skeleton::Model& skeleton, const std::filesystem::path& data_dir,
                            const std::string& tool, const TakeExclusion& exclude = {});

// The same from takes already retargeted (several fits, one retargeting).
FitReport fit_comfort_model(const skeleton::Model& skeleton, const RetargetedTakes& takes, const std::string& tool,
                            const TakeExclusion& exclude = {});

}  // namespace zebc::comfort

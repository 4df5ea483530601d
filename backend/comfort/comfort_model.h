// The comfort model as data: for each degree of freedom of the comfort
// domain (spine, clavicles, shoulders, elbows; docs/anatomy.md section 5) the
// histogram of the angles seen in motion capture and its kernel density,
// normalised so that its mode is 1, plus the provenance of the fit. This is
// what `stdlib/comfort.json` holds; `ComfortScorer` (scoring.h) turns it into
// lookup tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "backend/comfort/density.h"

namespace zebc::comfort {

// Per-DOF comfort is floored here before taking logs: an angle never seen
// in the data costs log(1e-6) = -13.8 instead of minus infinity.
inline constexpr double kComfortFloor = 1e-6;

struct DofDensity {
  std::string dof;       // skeleton DOF, e.g. "left_shoulder.z"
  std::string variable;  // the thesis' random variable (Tableau 6), e.g. "CMF_z^left_shoulder"
  SampleSummary summary;
  double bandwidth = 0;  // degrees
  double peak_density = 0;  // max of the density, 1/degree
  double peak_angle = 0;    // where it is reached, degrees
  AngleGrid grid;
  std::vector<std::uint32_t> histogram;  // grid.count counts
  std::vector<double> comfort;           // density / peak_density at the bin centres
};

struct TakeRecord {
  std::string file;  // file name inside the data folder
  std::size_t frames = 0;  // frames in the file
  std::size_t used = 0;    // frames that entered the fit
  bool t_pose_dropped = false;
};

struct Provenance {
  std::string tool;            // "zebc comfort-fit <version>"
  std::string data;            // data folder name
  std::vector<TakeRecord> takes;
  std::size_t frames = 0;      // frames that entered the fit, over all takes
  std::string calibration;     // where the rest-pose correction was measured
  std::string kernel = "gaussian";
  std::string bandwidth_rule = "silverman";  // 0.9 min(sd, IQR/1.34) n^-1/5
  double bin_degrees = 0.1;
  // How the retargeting went (docs/comfort.md): frames where a fit kept a
  // residual, the humerus twist found from the rig's elbow hinge (left,
  // right), the mean angle between the rig's forearm and our elbow's hinge plane.
  std::size_t unconverged_frames = 0;
  double hinge_correction_deg[2] = {0, 0};
  double elbow_off_hinge_mean_deg = 0;
};

struct ComfortModel {
  Provenance provenance;
  std::vector<DofDensity> dofs;

  const DofDensity* find(std::string_view dof) const;
};

// Fits one DOF from its samples (degrees): summary, Silverman bandwidth,
// histogram at `bin_degrees` padded by 6 bandwidths, KDE, normalisation.
DofDensity fit_dof(std::string dof, std::string variable, const std::vector<double>& samples,
                   double bin_degrees = 0.1);

}  // namespace zebc::comfort

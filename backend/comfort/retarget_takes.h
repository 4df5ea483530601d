// A folder of CC_Base takes retargeted to our skeleton, frame by frame: read
// every `*.bvh` (in file name order), calibrate the retargeting on the first
// take whose first frame is the conversion's T-pose, find the rig's elbow
// hinge from every frame, and retarget every other frame (dropping those
// T-pose frames). The comfort fit (fit_takes.h) turns the postures into
// densities; the realism benchmark (bench/mocap_realism.cpp) compares the
// solver with them.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "backend/comfort/retarget.h"
#include "backend/skeleton/model.h"
#include "frontend/source/data_error.h"

namespace zebc::comfort {

struct RetargetedTake {
  std::string file;           // file name inside the data folder, e.g. "001_01.bvh"
  std::size_t frames = 0;     // frames in the file
  bool t_pose_dropped = false;
  // File frame (0-based) of postures[0]: 1 when the T-pose was dropped.
  std::size_t first_frame = 0;
  std::vector<skeleton::Posture> postures;  // our posture at every frame used
  // Per posture: the angle (degrees) between the rig's line from the hip to
  // the neck and the world vertical, i.e. how far the person leans in the
  // world (our postures are relative to the pelvis, which hides it).
  std::vector<double> trunk_tilt_deg;
  RetargetStats stats;  // this take's frames
};

struct RetargetedTakes {
  std::string data;   // the data folder's name
  std::string calibration;  // "007_03.bvh frame 1 (T-pose)"
  std::array<double, 2> hinge_correction_deg = {0, 0};  // humerus twist from the elbow hinge, per side
  RetargetStats stats;  // every take's frames (add_stats in file order)
  std::vector<RetargetedTake> takes;
};

// The calibration (T-pose and elbow hinge) is the rig's, shared by every
// take (they must have the same bone offsets), so it reads all of them.
// A folder or take that cannot be used throws DataError, its message in the
// "file:line: error: message" style.
RetargetedTakes retarget_takes(const skeleton::Model& skeleton, const std::filesystem::path& data_dir);

}  // namespace zebc::comfort

// Which motion-capture frames the realism benchmark solves
// (bench/mocap_realism.cpp, docs/evaluation.md "Against people"): those in
// which the person stands upright and holds a hand in the signing space
// (signing_space.h), subsampled deterministically.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "backend/comfort/retarget_takes.h"
#include "backend/kinematics/data.h"
#include "backend/realism/signing_space.h"
#include "backend/skeleton/model.h"

namespace zebc::realism {

struct MocapFrame {
  std::size_t take = 0;     // index in RetargetedTakes::takes
  std::size_t posture = 0;  // index in that take's postures
  int subject = 0;
  std::array<bool, 2> hands = {false, false};  // left, right: in the signing space
};

struct FrameSelection {
  // The trunk is upright when both the person's trunk in the world (the
  // rig's hip-to-neck line, RetargetedTake::trunk_tilt_deg) and the thorax
  // on our skeleton (DIR!thorax against our vertical, i.e. relative to the
  // pelvis, the frame the solver works in) are within this of vertical.
  double max_trunk_tilt_deg = 20.0;
  // Of each take's qualifying frames, the 1st, (1 + stride)th, ...: the
  // choice depends on the take alone, not on which subjects are asked for.
  std::size_t stride = 1;
  std::vector<int> subjects;  // empty: every subject
};

struct SubjectCounts {
  std::size_t frames = 0;      // retargeted frames
  std::size_t upright = 0;     // with the trunk upright
  std::size_t qualifying = 0;  // upright, a hand in the signing space
  std::size_t selected = 0;    // after the stride
  std::size_t both_hands = 0;  // selected with both hands in the space
};

struct SelectedFrames {
  std::vector<MocapFrame> frames;  // in take and frame order
  std::map<int, SubjectCounts> per_subject;
};

// The CMU subject of a take, from its file name ("005_02.bvh" -> 5); -1 when
// the name does not start with digits and an underscore.
int subject_of(const std::string& file);

// Our thorax' tilt from the vertical, degrees: the angle of DIR!thorax to +Y.
double thorax_tilt_deg(const kinematics::Data& data, const skeleton::BoneAxes& thorax);

// Throws std::runtime_error when the model lacks the thorax' bone vector
// (or what SigningSpace needs).
SelectedFrames select_frames(const skeleton::Model& model, const SigningSpace& space,
                             const comfort::RetargetedTakes& takes, const FrameSelection& selection);

}  // namespace zebc::realism

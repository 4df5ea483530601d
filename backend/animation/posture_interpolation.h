// Interpolating between two postures joint by joint: each bone's DOF
// rotation (qZ * qY * qX, the part of its local rotation the DOFs make) is
// interpolated by quaternion slerp, then split back into the bone's DOF
// angles, choosing of the two Euler solutions the one nearest the linear
// interpolation of the angles (so no angle jumps by 360 degrees or flips to
// the other solution between frames). Then the joint dependencies are
// re-applied (ranges, distributions).
//
// A bone's angles are interpolated linearly instead (for the whole
// transition: a bone never switches half way) when slerp does not describe
// its movement: some DOF moves by 180 degrees or more (slerp's shorter way
// round is not the movement the angles describe: a shoulder raised from -50
// to 180 degrees passes through the front, not the back), or at 1/4, 1/2 or
// 3/4 of the way slerp's angles differ from the linear ones by more than 15
// degrees (near gimbal lock the Euler angles of a slerp swing fast). For a bone with fewer than three DOFs, a slerped
// rotation may need a little turn about an axis the bone has no DOF for; that
// part is dropped (the rotation is projected onto the bone's DOFs).
#pragma once

#include "backend/skeleton/model.h"

namespace zebc::animation {

// s in [0, 1]: 0 gives `from`, 1 gives `to` (exactly, up to the dependencies).
skeleton::Posture interpolate_posture(const skeleton::Model& model, const skeleton::Posture& from,
                                      const skeleton::Posture& to, double s);

}  // namespace zebc::animation

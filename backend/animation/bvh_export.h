// An animation as BVH, in the profile every common importer reads
// (docs/architecture.md "Output formats"; Blender's importer and three.js'
// BVHLoader are the references):
//  - one joint per skeleton bone, named like the bone (`elbow_l`,
//    `index_2_r`: letters, digits and `_` only), in the model's depth-first
//    order; the ROOT is the model's root bone (`belly`);
//  - the ROOT has 6 channels `Xposition Yposition Zposition Zrotation
//    Yrotation Xrotation`, every other joint the 3 rotation channels
//    `Zrotation Yrotation Xrotation`, even a bone without DOF (all zero);
//  - OFFSETs and positions in centimetres (skeleton units x model.unit_cm),
//    from the rest pose, in world axes (+Y up, +Z forward, +X the signer's
//    left): at zero rotations the BVH is the rest pose, every joint frame
//    aligned with the world;
//  - an `End Site` on every leaf at the end of its bone (its length along
//    its directing axis);
//  - `Frame Time` with 10 decimals (0.0400000000), values with 9.
// A joint's rotation channels are the rotation of its bone relative to the
// rest pose, expressed in world axes at rest (W_rest * D * W_rest^-1 for the
// DOF rotation D); its Euler angles are chosen frame after frame nearest the
// previous frame's, so the curves have no 360-degree jumps.
#pragma once

#include <string>

#include "backend/animation/animation.h"
#include "backend/bvh/bvh.h"
#include "backend/skeleton/model.h"

namespace zebc::animation {

// The BVH document of an animation (joints[i] is bone i).
bvh::Bvh to_bvh(const skeleton::Model& model, const Animation& animation);

// The BVH file's text: write_bvh_text(to_bvh(model, animation)).
std::string write_bvh(const skeleton::Model& model, const Animation& animation);

}  // namespace zebc::animation

// A real BVH client for zebc's tests: loads each BVH file named on the command
// line with three.js' BVHLoader, plays its clip with an AnimationMixer and
// prints, as JSON on stdout, every joint's world position (the file's units)
// at the requested frames (an end site as `<its joint>.end`):
//   node bvh_positions.mjs --frames 0,5,12 a.bvh b.bvh
//   -> {"a.bvh": {"frame_time": 0.04, "frames": 13,
//                 "positions": {"0": {"belly": [x, y, z], ...}, ...}}, ...}
// A frame past a file's last is clamped to its last. Exit code 1 on any error.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { parseArgs } from './cli_args.mjs';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

function positionsOf(text, frames) {
  const result = new BVHLoader().parse(text);
  const bones = result.skeleton.bones;
  const root = bones[0];
  const mixer = new THREE.AnimationMixer(root);
  const action = mixer.clipAction(result.clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const times = result.clip.tracks[0].times;
  const out = { frames: times.length, frame_time: times.length > 1 ? times[1] - times[0] : 0, positions: {} };
  const world = new THREE.Vector3();
  for (const requested of frames) {
    const f = Math.min(requested, times.length - 1);
    // A LoopOnce action that reached its end stays paused: rewind it first.
    action.reset();
    mixer.setTime(times[f]);
    root.updateMatrixWorld(true);
    const joints = {};
    for (const bone of bones) {
      bone.getWorldPosition(world);
      // End sites have no name in BVH: BVHLoader calls them all ENDSITE.
      const name = bone.name === 'ENDSITE' ? `${bone.parent.name}.end` : bone.name;
      joints[name] = [world.x, world.y, world.z];
    }
    out.positions[String(requested)] = joints;
  }
  return out;
}

const { files, frames } = parseArgs(process.argv.slice(2));
const report = {};
for (const file of files) report[file] = positionsOf(readFileSync(file, 'utf8'), frames);
process.stdout.write(JSON.stringify(report));

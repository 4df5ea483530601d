// A real glTF client for zebc's tests: every file named goes through the
// Khronos glTF validator and three.js' GLTFLoader (parsed from its bytes,
// nothing fetched but the .gltf's own data: URI), and its first animation is
// played with an AnimationMixer:
//   node gltf_check.mjs --frames 0,5,12 a.gltf b.glb
//   -> {"a.gltf": {"errors": 0, "warnings": 0, "messages": [...],
//                  "joints": 47, "animations": [{"name", "duration", "tracks"}],
//                  "key_postures": [[{"key_posture", "start_s", "hold_s"}]],
//                  "positions": {"0": {"belly": [x, y, z], ...}, ...}}, ...}
// The positions are the skin's joints' world positions (metres) at the
// requested frames of the first animation (a frame past the last is clamped
// to the last). Exit code 0 when every file was read (the caller judges the
// figures), 1 on an error, 2 on a usage error.
import { readFileSync } from 'node:fs';
import * as THREE from 'three';
import { parseArgs } from './cli_args.mjs';
import validator from 'gltf-validator';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// three.js' FileLoader reports progress with the browser's ProgressEvent
// while it reads the .gltf's data: URI; Node has Event but not it.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, init);
  }
};

async function validate(bytes) {
  const report = await validator.validateBytes(new Uint8Array(bytes), { maxIssues: 50 });
  const issues = report.issues;
  return {
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    messages: issues.messages.filter((m) => m.severity <= 1).map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`),
  };
}

function load(bytes) {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

function positionsOf(gltf, skinned, frames) {
  const clip = gltf.animations[0];
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const times = clip.tracks[0].times;
  const world = new THREE.Vector3();
  const out = {};
  for (const requested of frames) {
    const f = Math.min(requested, times.length - 1);
    action.reset();  // a LoopOnce action that reached its end stays paused
    mixer.setTime(times[f]);
    gltf.scene.updateMatrixWorld(true);
    const joints = {};
    for (const bone of skinned.skeleton.bones) {
      bone.getWorldPosition(world);
      joints[bone.name] = [world.x, world.y, world.z];
    }
    out[String(requested)] = joints;
  }
  return out;
}

async function check(path, frames) {
  const bytes = readFileSync(path);
  const result = await validate(bytes);
  const gltf = await load(bytes);
  let skinned = null;
  gltf.scene.traverse((o) => { if (o.isSkinnedMesh && !skinned) skinned = o; });
  result.joints = skinned ? skinned.skeleton.bones.length : 0;
  result.animations = gltf.animations.map((a) => ({ name: a.name, duration: a.duration, tracks: a.tracks.length }));
  result.key_postures = (gltf.parser.json.animations ?? []).map((a) => a.extras?.key_postures ?? []);
  if (skinned && gltf.animations.length > 0) result.positions = positionsOf(gltf, skinned, frames);
  return result;
}

const { files, frames } = parseArgs(process.argv.slice(2));
if (files.length === 0) {
  console.error('usage: node gltf_check.mjs [--frames 0,5,12] FILE.gltf|FILE.glb...');
  process.exit(2);
}
const report = {};
for (const file of files) report[file] = await check(file, frames);
process.stdout.write(JSON.stringify(report));

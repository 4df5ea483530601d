// zebc view: the browser side of the HTML viewer. The page carries all it
// needs (three.js, OrbitControls and the data as inline scripts) and works
// from file:// with no network; only `zebc view --watch` pages talk to their
// own server (GET /state, GET /data.json).

const SPEEDS = [0.25, 0.5, 1, 1.5, 2];
const COMPARE_OFFSET_X = 0.9;   // the second signer stands this far to the first one's left (+X)
const FLOOR_BELOW_ROOT = 0.95;  // no feet in the skeleton: the floor is this far below the root joint
const HELD_EPSILON_S = 1e-3;    // a time this close to a hold counts as the key posture
const LOOP_REST_S = 0.5;        // a rest on the last frame, so that a looping sign's end is seen
const ARROW_LENGTH = 0.05;      // orientation arrows (m): longer than a phalanx, shorter than a hand
const STATUS_COLOURS = { met: 0x1e9e57, approximate: 0xdd8c00, unmet: 0xdc3a3a };
const STATUS_RANK = { unmet: 0, approximate: 1, met: 2 };

const $ = (id) => document.getElementById(id);

// Everything the page knows; window.zebcViewer reads it.
const app = {
  THREE: null, renderer: null, scene: null, camera: null, controls: null, frame: null, floor: null,
  data: null, views: [], signIndex: 0, time: 0, playing: false, speed: 1, loop: true, showTargets: true,
  loopRest: 0, lastTick: null, ready: false, readyMs: null, framesDrawn: 0, dirty: true,
  generation: 0, status: 'ok', errorDiagnostics: null, connection: 'local', failedPolls: 0,
  cameraTween: null, hovered: null, panelFor: null, clockText: null, error: null,
};

// ---------------------------------------------------------------- data

const signOf = (runtime) => runtime?.view.signs[runtime.signIndex] ?? null;
const firstSign = () => signOf(app.views[0]);
const durationOf = (sign) => sign?.duration_s ?? 0;
const laneName = (v) => 'AB'[v];   // the views in compare mode
const fixed = (x, digits) => (typeof x === 'number' ? x.toFixed(digits) : '–');

// The one timeline: the longest of the views' signs (each signer is clamped to its own).
function timelineDuration() {
  return Math.max(0, ...app.views.map((r) => durationOf(signOf(r))));
}

function heldKeyPosture(sign, t) {
  return sign?.key_postures.find((kp) =>
    t >= kp.start_s - HELD_EPSILON_S && t <= kp.start_s + kp.hold_s + HELD_EPSILON_S) ?? null;
}

// The key posture whose constraints are drawn: the one held, or the last one
// reached (during a transition the targets just met stay in view).
function reachedKeyPosture(sign, t) {
  let reached = sign?.key_postures[0] ?? null;
  for (const kp of sign?.key_postures ?? []) if (kp.start_s <= t + HELD_EPSILON_S) reached = kp;
  return reached;
}

// The frame interval holding t: its first frame and the fraction into it.
function frameAt(times, t) {
  const last = times.length - 1;
  if (last <= 0 || t <= times[0]) return { i: 0, alpha: 0 };
  if (t >= times[last]) return { i: last, alpha: 0 };
  let lo = 0, hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid; else hi = mid;
  }
  return { i: lo, alpha: (t - times[lo]) / (times[hi] - times[lo]) };
}

function viewDiagnostics(data) {
  return (data?.views ?? []).flatMap((view) => view.diagnostics ?? []);
}

// A DOM element with a class and a text: never HTML, the sources hold `<` and `|`.
function el(tag, className, text, ...children) {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined && text !== null) node.textContent = text;
  node.append(...children);
  return node;
}

// ---------------------------------------------------------------- the signer

const bodyMaterials = new Map();

function bodyMaterial(colour = [0.45, 0.45, 0.45]) {
  const key = colour.join();
  if (!bodyMaterials.has(key)) {
    // Linear RGB, as zebc's glTF body (COLOR_0).
    const color = new app.THREE.Color().setRGB(...colour);
    bodyMaterials.set(key, new app.THREE.MeshStandardMaterial({ color, roughness: 0.72 }));
  }
  return bodyMaterials.get(key);
}

// One capsule (a sphere when a == b) rigidly attached to its bone.
function buildPart(part) {
  const { THREE } = app;
  const a = new THREE.Vector3(...part.a), b = new THREE.Vector3(...part.b);
  const axis = b.clone().sub(a);
  const length = axis.length();
  const [caps, sides] = part.radius < 0.012 ? [2, 6] : [4, 14];   // phalanges and eyes: few triangles
  const geometry = length < 1e-6 ? new THREE.SphereGeometry(part.radius, sides, caps + 3)
    : new THREE.CapsuleGeometry(part.radius, length, caps, sides);
  const mesh = new THREE.Mesh(geometry, bodyMaterial(part.color));
  mesh.position.addVectors(a, b).multiplyScalar(0.5);
  if (length >= 1e-6) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), axis.normalize());
  return mesh;
}

// The bones as nodes (position = the rest offset, no rest rotation) carrying
// the body's parts, in a group that compare mode moves aside.
function buildSigner(view, index) {
  const { THREE } = app;
  const group = new THREE.Group();
  group.position.x = index * COMPARE_OFFSET_X;
  const bones = view.skeleton.bones;
  const nodes = bones.map((bone) => Object.assign(new THREE.Object3D(), { name: bone.name }));
  bones.forEach((bone, i) => {
    nodes[i].position.fromArray(bone.offset);
    (bone.parent >= 0 ? nodes[bone.parent] : group).add(nodes[i]);
  });
  for (const part of view.skeleton.parts) nodes[part.bone]?.add(buildPart(part));
  const markers = new THREE.Group();
  group.add(markers);
  return { view, group, nodes, root: bones.findIndex((b) => b.parent < 0), markers, markersFor: null, signIndex: 0 };
}

const slerpScratch = [0, 0, 0, 1];

// The posture at time t (clamped to the sign): slerp between the two frames'
// quaternions, lerp of the root translation.
function poseSigner(runtime, t) {
  const sign = signOf(runtime);
  if (!sign?.times.length) return;
  const { i, alpha } = frameAt(sign.times, Math.min(t, sign.duration_s));
  const j = Math.min(i + 1, sign.times.length - 1);
  runtime.nodes.forEach((node, b) => {
    const track = sign.rotations[b];
    if (!track) return;
    app.THREE.Quaternion.slerpFlat(slerpScratch, 0, track, 4 * i, track, 4 * j, alpha);
    node.quaternion.fromArray(slerpScratch);
  });
  const root = runtime.nodes[runtime.root], tr = sign.root_translation;
  if (root && tr?.length >= 3 * (j + 1)) {
    root.position.fromArray(tr, 3 * i).lerp(new app.THREE.Vector3().fromArray(tr, 3 * j), alpha);
  }
}

// ---------------------------------------------------------------- constraint targets

const markerMaterials = new Map();
let markerGeometry = null;

function markerMaterial(status, kind) {
  const key = status + kind;
  if (!markerMaterials.has(key)) {
    const { THREE } = app;
    // Met targets step back (they crowd the fingers); the others stand out.
    const opacity = kind === 'value' ? 0.6 : status === 'met' ? 0.55 : 0.95;
    // Drawn over the body: a target inside the hand or behind it stays in sight.
    const options = { color: STATUS_COLOURS[status] ?? STATUS_COLOURS.unmet, transparent: true, opacity, depthTest: false };
    markerMaterials.set(key, kind === 'line' ? new THREE.LineBasicMaterial(options)
      : new THREE.MeshBasicMaterial(kind === 'hit' ? { visible: false } : options));
  }
  return markerMaterials.get(key);
}

function markerMesh(shape, material, scale, constraint) {
  const { THREE } = app;
  markerGeometry ??= {
    sphere: new THREE.SphereGeometry(1, 14, 10),
    shaft: new THREE.CylinderGeometry(1, 1, 1, 8).translate(0, 0.5, 0),
    head: new THREE.ConeGeometry(1, 1, 12).translate(0, 0.5, 0),
  };
  const mesh = new THREE.Mesh(markerGeometry[shape], material);
  mesh.scale.set(...scale);
  mesh.renderOrder = 10;
  Object.assign(mesh.userData, { constraint, baseScale: mesh.scale.clone(), round: shape === 'sphere' });
  return mesh;
}

// An arrow from origin along a direction, of meshes (not lines) so that the
// pointer can hover it; an invisible thicker shaft makes it easier to catch.
function arrow(origin, direction, status, thin, constraint) {
  const { THREE } = app;
  const group = new THREE.Group();
  const [r, length, head] = thin ? [0.0009, ARROW_LENGTH * 0.85, 0.011] : [0.0018, ARROW_LENGTH, 0.016];
  const material = markerMaterial(status, thin ? 'value' : 'solid');
  const tip = markerMesh('head', material, [r * 3, head, r * 3], constraint);
  tip.position.y = length - head;
  group.add(markerMesh('shaft', material, [r, length - head, r], constraint), tip);
  if (!thin) group.add(markerMesh('shaft', markerMaterial(status, 'hit'), [0.007, length, 0.007], constraint));
  group.position.fromArray(origin);
  const dir = new THREE.Vector3(...direction);
  if (dir.lengthSq() > 0) group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir.normalize());
  return group;
}

// Place: a sphere at the target (and a larger invisible one to hover), a line from the site.
function placeMarker(constraint) {
  const { THREE } = app;
  const group = new THREE.Group();
  for (const [material, r] of [[markerMaterial(constraint.status, 'solid'), 0.0075], [markerMaterial(constraint.status, 'hit'), 0.016]]) {
    const sphere = markerMesh('sphere', material, [r, r, r], constraint);
    sphere.position.fromArray(constraint.target);
    group.add(sphere);
  }
  if (constraint.value) {
    const points = [constraint.value, constraint.target].map((p) => new THREE.Vector3(...p));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points), markerMaterial(constraint.status, 'line'));
    line.renderOrder = 10;
    group.add(line);
  }
  return group;
}

function constraintMarker(constraint) {
  if (constraint.kind === 'place') return placeMarker(constraint);
  const group = new app.THREE.Group();
  const origin = constraint.origin ?? [0, 0, 0];
  group.add(arrow(origin, constraint.target, constraint.status, false, constraint));
  // The bone's own direction only where it is off: a met one lies along the target's.
  if (constraint.value && constraint.status !== 'met') group.add(arrow(origin, constraint.value, constraint.status, true, constraint));
  return group;
}

// The markers of the key posture reached, rebuilt only when it changes.
function updateMarkers(runtime) {
  const kp = reachedKeyPosture(signOf(runtime), app.time);
  const key = kp && `${runtime.signIndex}:${kp.number}`;
  if (key === runtime.markersFor) return;
  runtime.markersFor = key;
  for (const child of [...runtime.markers.children]) {
    child.removeFromParent();
    child.traverse((o) => { if (o.isLine) o.geometry.dispose(); });
  }
  for (const constraint of kp?.constraints ?? []) {
    constraint._marker = constraintMarker(constraint);
    runtime.markers.add(constraint._marker);
  }
}

// ---------------------------------------------------------------- scene and camera

function createScene() {
  const { THREE } = app;
  app.scene = new THREE.Scene();
  app.scene.background = new THREE.Color(getComputedStyle(document.body).getPropertyValue('--scene').trim() || '#e8ecf1');
  // Sky and ground, a key light from the viewer's upper right, a fill from behind on the left: the volumes read.
  const key = new THREE.DirectionalLight(0xffffff, 2.2);
  key.position.set(1.5, 3, 4);
  const fill = new THREE.DirectionalLight(0xffffff, 0.6);
  fill.position.set(-3, 1, -1);
  app.scene.add(new THREE.HemisphereLight(0xffffff, 0x7a7268, 2.1), key, fill);
  app.camera = new THREE.PerspectiveCamera(30, 1, 0.02, 50);
}

// Multisampling halves a software renderer's frame rate (no GPU) and delays
// its first frame: there the context goes without; with a GPU an antialiased
// context replaces the probe (a few milliseconds).
function webglContext(canvas) {
  const options = { alpha: false, powerPreference: 'high-performance' };
  const probe = canvas.getContext('webgl2', { ...options, antialias: false });
  if (!probe) throw new Error('this browser has no WebGL 2');
  const info = probe.getExtension('WEBGL_debug_renderer_info');
  const name = String(probe.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : probe.RENDERER));
  if (/swiftshader|llvmpipe|softpipe|software/i.test(name)) return probe;
  probe.getExtension('WEBGL_lose_context')?.loseContext();
  const fresh = canvas.cloneNode(false);
  canvas.replaceWith(fresh);
  return fresh.getContext('webgl2', { ...options, antialias: true });
}

// Made once the page is laid out: the drawing buffer gets its final size
// before the context exists (resizing it costs 100 ms to a software renderer).
function createRenderer(canvas, OrbitControls) {
  const ratio = Math.min(window.devicePixelRatio || 1, 2);
  canvas.width = Math.max(1, Math.round(canvas.clientWidth * ratio));
  canvas.height = Math.max(1, Math.round(canvas.clientHeight * ratio));
  const context = webglContext(canvas);
  app.renderer = new app.THREE.WebGLRenderer({ canvas: context.canvas, context });
  app.renderer.setPixelRatio(ratio);
  app.controls = new OrbitControls(app.camera, context.canvas);
  app.controls.zoomSpeed = 0.8;
  app.controls.addEventListener('change', () => { app.dirty = true; });
  app.controls.addEventListener('start', () => { app.cameraTween = null; });
}

// What the camera frames: the space the signers move in, every sign of the
// file sampled at a dozen moments, so that no sign leaves the picture.
function frameBox() {
  const { THREE } = app;
  const box = new THREE.Box3();
  for (const runtime of app.views) {
    const current = runtime.signIndex;
    runtime.view.signs.forEach((sign, s) => {
      runtime.signIndex = s;
      for (let k = 0; k <= 12; k++) {
        poseSigner(runtime, (sign.duration_s * k) / 12);
        runtime.group.updateWorldMatrix(true, true);
        box.expandByObject(runtime.group);
      }
    });
    runtime.signIndex = current;
  }
  if (box.isEmpty()) box.set(new THREE.Vector3(-0.3, 0.7, -0.2), new THREE.Vector3(0.3, 1.8, 0.2));
  return box.expandByScalar(0.05);
}

// The frame, the floor (under the signer, or between the two) and the front
// view: at the start, and when a watched file first compiles.
function frameSigners() {
  const first = app.views[0];
  if (!app.floor) app.scene.add(app.floor = new app.THREE.GridHelper(4, 20, 0xa9b1bc, 0xc9ced6));
  const rootY = first?.view.skeleton.bones[first.root]?.offset[1] ?? 1;
  app.floor.position.set((app.views.length - 1) * COMPARE_OFFSET_X / 2, rootY - FLOOR_BELOW_ROOT, 0);
  app.frame = frameBox();
  setCamera('front', false);
}

// A camera preset: where the camera stands to see the whole frame, and what it looks at.
function cameraPreset(name) {
  const { THREE, camera } = app;
  const centre = app.frame.getCenter(new THREE.Vector3());
  const size = app.frame.getSize(new THREE.Vector3());
  const tan = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
  const fit = (h, w) => Math.max(h, w / camera.aspect) / 2 / tan;
  const position = centre.clone();
  if (name === 'side') position.x -= fit(size.y, size.z) + size.x / 2;   // from the signer's right
  else if (name === 'top') position.add(new THREE.Vector3(0, fit(size.z, size.x) + size.y / 2, 0.02));
  else position.z += fit(size.y, size.x) + size.z / 2;                   // facing the signer
  return { position, target: centre };
}

function setCamera(name, animate = true) {
  const preset = cameraPreset(name);
  app.cameraTween = { from: app.camera.position.clone(), fromTarget: app.controls.target.clone(), ...preset, start: performance.now(), ms: animate ? 300 : 0 };
  stepCameraTween(performance.now());
}

function stepCameraTween(now) {
  const tween = app.cameraTween;
  if (!tween) return;
  const k = tween.ms > 0 ? Math.min(1, (now - tween.start) / tween.ms) : 1;
  const ease = k * k * (3 - 2 * k);
  app.camera.position.lerpVectors(tween.from, tween.position, ease);
  app.controls.target.lerpVectors(tween.fromTarget, tween.target, ease);
  app.controls.update();
  if (k >= 1) app.cameraTween = null;
  app.dirty = true;
}

function resize() {
  const canvas = app.renderer.domElement;
  const w = canvas.clientWidth, h = canvas.clientHeight, ratio = app.renderer.getPixelRatio();
  if (!w || !h) return;
  if (canvas.width !== Math.round(w * ratio) || canvas.height !== Math.round(h * ratio)) app.renderer.setSize(w, h, false);
  app.camera.aspect = w / h;
  app.camera.updateProjectionMatrix();
  app.dirty = true;
}

// ---------------------------------------------------------------- views and signs

// (Re)builds the signers from a data object; the camera, the time and the sign stay.
function loadViews(data) {
  const previous = firstSign()?.name;
  for (const runtime of app.views) {
    runtime.group.removeFromParent();
    runtime.group.traverse((o) => o.geometry?.dispose());
  }
  app.data = data;
  app.views = (data.views ?? []).slice(0, 2).map(buildSigner);
  for (const runtime of app.views) app.scene.add(runtime.group);
  const byName = app.views[0]?.view.signs.findIndex((s) => s.name === previous) ?? -1;
  selectSign(byName >= 0 ? byName : app.signIndex, true);
}

// The same sign in every view: by name where the other view has it, else by position.
function selectSign(index, keepTime = false) {
  const count = app.views[0]?.view.signs.length ?? 0;
  app.signIndex = Math.max(0, Math.min(index | 0, count - 1));
  const name = app.views[0]?.view.signs[app.signIndex]?.name;
  for (const runtime of app.views) {
    const byName = runtime.view.signs.findIndex((s) => s.name === name);
    runtime.signIndex = byName >= 0 ? byName : Math.max(0, Math.min(app.signIndex, runtime.view.signs.length - 1));
    runtime.markersFor = null;
  }
  app.time = keepTime ? Math.min(app.time, timelineDuration()) : 0;
  app.loopRest = 0;
  renderSignHeader();
  buildTimeline();
  if (app.ready) renderPanel();   // before the first frame the panel waits: draw() builds it next
  app.dirty = true;
}

function renderSignHeader() {
  const signs = app.views.map(signOf);
  const sign = signs[0];
  $('sign-name').textContent = [...new Set(signs.filter(Boolean).map((s) => s.name))].join(' vs ') || 'no sign';
  $('sign-meta').textContent = [app.views.map((r) => r.view.label).join('  vs  '), sign && `${sign.handedness}-handed`,
    sign && `${signs.map((s) => fixed(durationOf(s), 2)).join(' / ')} s`, sign && `${sign.fps} fps`].filter(Boolean).join(' · ');
  $('sign-meta').title = sign?.range ?? '';
  if (sign) document.title = `${sign.name} · zebc view`;
  const select = $('sign-select');
  select.replaceChildren(...(app.views[0]?.view.signs ?? []).map((s, i) => Object.assign(el('option', '', s.name), { value: i })));
  select.value = String(app.signIndex);
  $('sign-picker').hidden = select.options.length < 2;
}

// ---------------------------------------------------------------- timeline

function keyPostureMark(kp, duration, v) {
  const at = duration > 0 ? kp.start_s / duration : 0;
  const label = el('span', 'label', `KP${kp.number}`);
  if (at < 0.03) label.style.transform = 'none';   // the labels at either end stay inside
  else if (at > 0.97) label.style.transform = 'translateX(-100%)';
  const hold = el('div', 'hold');
  hold.style.width = `${duration > 0 ? (kp.hold_s / duration) * 100 : 0}cqw`;   // of the lanes' width
  const mark = el('div', 'kp-mark' + (kp.accepted === false ? ' unaccepted' : ''), null, hold, el('div', 'tick'), label);
  mark.style.left = `${at * 100}%`;
  Object.assign(mark.dataset, { start: kp.start_s, view: v, number: kp.number });
  mark.title = `KP${kp.number}: reached at ${fixed(kp.start_s, 2)} s, held ${fixed(kp.hold_s, 2)} s · IK ${fixed(kp.ik_score, 4)}` +
    ` · comfort ${fixed(kp.comfort, 2)}${kp.accepted === false ? ' · not accepted' : ''}`;
  return mark;
}

function buildTimeline() {
  const duration = timelineDuration();
  $('timeline-rows').replaceChildren(...app.views.map((runtime, v) => el('div', 'kp-lane', null,
    ...(app.views.length > 1 ? [el('span', 'lane-name', laneName(v))] : []),
    ...(signOf(runtime)?.key_postures ?? []).map((kp) => keyPostureMark(kp, duration, v)))));
  $('timeline').classList.toggle('compare', app.views.length > 1);
  $('timeline').setAttribute('aria-valuemax', fixed(duration, 2));
  $('duration').textContent = fixed(duration, 2);
  app.clockText = null;
}

// The time under the pointer, snapped to a key posture's start within 6 px.
function timeAtPointer(event) {
  const rect = $('timeline-inner').getBoundingClientRect();
  const duration = timelineDuration();
  const x = Math.max(0, Math.min(rect.width, event.clientX - rect.left));
  for (const mark of $('timeline-rows').querySelectorAll('.kp-mark')) {
    const start = Number(mark.dataset.start);
    if (Math.abs((start / duration) * rect.width - x) <= 6) return start;
  }
  return rect.width > 0 ? (x / rect.width) * duration : 0;
}

function bindTimeline() {
  const timeline = $('timeline');
  let dragging = false;
  timeline.addEventListener('pointerdown', (event) => {
    dragging = true;
    timeline.setPointerCapture(event.pointerId);
    setPlaying(false);   // scrubbing is looking: the animation waits
    setTime(timeAtPointer(event));
  });
  timeline.addEventListener('pointermove', (event) => { if (dragging) setTime(timeAtPointer(event)); });
  for (const type of ['pointerup', 'pointercancel']) timeline.addEventListener(type, () => { dragging = false; });
}

// The clock, the playhead and the current key posture: DOM writes only on a change.
function updateClock() {
  const sign = firstSign();
  const duration = timelineDuration();
  const held = heldKeyPosture(sign, app.time);
  const frame = sign ? frameAt(sign.times, Math.min(app.time, sign.duration_s)).i : 0;
  const percent = `${duration > 0 ? (app.time / duration) * 100 : 0}%`;
  $('playhead').style.left = percent;
  $('played').style.width = percent;
  const text = `${fixed(app.time, 2)}|${held?.number}|${frame}`;
  if (text === app.clockText) return;
  app.clockText = text;
  $('time').textContent = fixed(app.time, 2);
  $('time').title = `frame ${frame}`;
  const current = $('current-kp');
  current.textContent = held ? `KP${held.number} held` : sign?.key_postures.length ? 'transition' : '';
  current.classList.toggle('held', !!held);
  $('timeline').setAttribute('aria-valuenow', fixed(app.time, 2));
  $('timeline').setAttribute('aria-valuetext', `${fixed(app.time, 2)} s, ${current.textContent}`);
  for (const mark of $('timeline-rows').querySelectorAll('.kp-mark')) {
    const kp = heldKeyPosture(signOf(app.views[mark.dataset.view]), app.time);
    mark.classList.toggle('current', String(kp?.number) === mark.dataset.number);
  }
}

// ---------------------------------------------------------------- side panel

function keyPostureRow(kp, held) {
  const row = el('li', 'kp-row' + (kp === held ? ' current' : ''), null,
    el('span', 'name', `KP${kp.number}`), el('span', 'when', `${fixed(kp.start_s, 2)} s · hold ${fixed(kp.hold_s, 2)} s`),
    el('span', 'badge ' + (kp.accepted ? 'ok' : 'no'), kp.accepted ? 'accepted' : 'not accepted'),
    el('span', 'figures', `IK score ${fixed(kp.ik_score, 4)} · comfort ${fixed(kp.comfort, 3)}`));
  row.title = `Go to KP${kp.number}`;
  row.addEventListener('click', () => { setPlaying(false); setTime(kp.start_s); });
  return row;
}

// Where a constraint comes from: its statement and, for one written in the
// standard library, the innermost call in the user's file that brought it in.
function constraintOrigin(c) {
  const location = c.location ?? '';
  const call = (c.expansion ?? []).find((e) => !e.includes('<stdlib>'));
  return location.startsWith('<stdlib>') && call ? `${location} · from ${call}` : location;
}

function constraintRow(c) {
  const row = el('li', 'constraint', null, el('span', 'dot ' + c.status), el('span', 'src', c.source || c.label),
    el('span', 'score', `${fixed(c.score, 4)} · ${fixed(c.residual, 2)} ${c.residual_unit}`),
    el('span', 'where', `${c.kind} ${c.subject} · ${constraintOrigin(c)}`));
  row.title = `${c.status}: ${c.label}`;
  row.addEventListener('mouseenter', () => highlightConstraint(c));
  row.addEventListener('mouseleave', () => highlightConstraint(null));
  c._row = row;
  return row;
}

function diagnosticNode(d) {
  return el('div', 'diag', null,
    el('div', 'head', null, el('span', 'sev ' + d.severity, d.severity), el('span', 'code', d.code), el('span', '', d.message)),
    el('div', 'loc', d.location),
    ...(d.source ? [el('pre', '', d.source)] : []),
    ...(d.notes ?? []).map((note) => el('div', 'note', note?.message ?? note)));
}

const heading = (title, count) => el('h2', '', title, ...(count ? [' ', el('span', 'count', count)] : []));
const listOr = (items, empty) => (items.length ? el('ul', 'list', null, ...items) : el('p', 'empty', empty));

function viewSection(runtime, v) {
  const sign = signOf(runtime);
  const reached = reachedKeyPosture(sign, Math.min(app.time, durationOf(sign)));
  const held = heldKeyPosture(sign, app.time);
  const constraints = [...(reached?.constraints ?? [])];
  const met = constraints.filter((c) => c.status === 'met').length;
  // What went wrong first; the solver's order otherwise (the sort is stable).
  constraints.sort((a, b) => (STATUS_RANK[a.status] ?? 0) - (STATUS_RANK[b.status] ?? 0));
  const diagnostics = runtime.view.diagnostics ?? [];
  return [
    ...(app.views.length > 1 ? [el('div', 'view-heading', null, el('b', '', laneName(v)), runtime.view.label)] : []),
    heading('Key postures'), listOr((sign?.key_postures ?? []).map((kp) => keyPostureRow(kp, held)), 'no key posture'),
    heading(reached ? `Constraints · KP${reached.number}${held ? '' : ' (last reached)'}` : 'Constraints',
      constraints.length && `${met}/${constraints.length} met`),
    listOr(constraints.map(constraintRow), 'none'),
    heading('Diagnostics', String(diagnostics.length)),
    ...(diagnostics.length ? diagnostics.map(diagnosticNode) : [el('p', 'empty', 'none')]),
  ];
}

// What the panel shows: the key posture held or reached in each view.
function panelKey() {
  return app.views.map((r) => {
    const sign = signOf(r);
    return `${r.signIndex}:${reachedKeyPosture(sign, Math.min(app.time, durationOf(sign)))?.number}:${heldKeyPosture(sign, app.time)?.number}`;
  }).join('|');
}

function renderPanel() {
  const panel = $('panel');
  const scroll = panel.scrollTop;
  panel.replaceChildren(...app.views.flatMap(viewSection));
  if (!app.views.length) panel.append(el('p', 'empty', 'No signer yet.'));
  panel.scrollTop = scroll;
  app.panelFor = panelKey();
}

// ---------------------------------------------------------------- hover

// The hovered constraint's marker thickens (spheres grow, arrows keep their
// length) and its row in the panel lights up; hovering the row does the same.
function highlightConstraint(constraint) {
  if (app.hovered === constraint) return;
  for (const c of [app.hovered, constraint]) {
    const k = c === constraint ? 1.8 : 1;
    c?._marker?.traverse((o) => {
      const base = o.userData.baseScale;
      if (base && o.material.visible) o.scale.set(base.x * k, base.y * (o.userData.round ? k : 1), base.z * k);
    });
    c?._row?.classList.toggle('hover', c === constraint);
  }
  app.hovered = constraint;
  app.dirty = true;
}

function constraintUnderPointer(event) {
  if (!app.showTargets) return null;
  const { THREE } = app;
  const rect = app.renderer.domElement.getBoundingClientRect();
  const pointer = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, 1 - ((event.clientY - rect.top) / rect.height) * 2);
  app.raycaster ??= new THREE.Raycaster();
  app.raycaster.setFromCamera(pointer, app.camera);
  const hits = app.raycaster.intersectObjects(app.views.map((r) => r.markers), true);
  return hits.find((hit) => hit.object.isMesh)?.object.userData.constraint ?? null;
}

function showTooltip(c, event) {
  const tip = $('tooltip');
  tip.hidden = !c;
  if (!c) return;
  tip.replaceChildren(el('code', '', c.source || c.label), el('div', '', `${c.kind} ${c.subject} · ${c.status}`),
    el('div', 'meta', `score ${fixed(c.score, 4)} · residual ${fixed(c.residual, c.residual_unit === 'deg' ? 2 : 3)} ${c.residual_unit}`),
    el('div', 'meta', c.location), ...(c.expansion?.length ? [el('div', 'meta', `in ${c.expansion.join(', in ')}`)] : []));
  const stage = $('stage').getBoundingClientRect();
  const x = event.clientX - stage.left, y = event.clientY - stage.top;
  // Inside the stage: flipped to the left of or above the pointer near the edges.
  tip.style.left = `${x + 14 + tip.offsetWidth > stage.width ? Math.max(0, x - 14 - tip.offsetWidth) : x + 14}px`;
  tip.style.top = `${y + 14 + tip.offsetHeight > stage.height ? Math.max(0, y - 14 - tip.offsetHeight) : y + 14}px`;
}

function bindHover() {
  const canvas = app.renderer.domElement;
  canvas.addEventListener('pointermove', (event) => {
    if (event.buttons) return;   // turning the camera, not pointing
    const c = constraintUnderPointer(event);
    if (c && c !== app.hovered) c._row?.scrollIntoView({ block: 'nearest' });
    highlightConstraint(c);
    showTooltip(c, event);
    canvas.style.cursor = c ? 'help' : '';
  });
  canvas.addEventListener('pointerleave', () => { highlightConstraint(null); showTooltip(null); });
}

// ---------------------------------------------------------------- transport and keys

function setTime(t) {
  app.time = Math.max(0, Math.min(Number(t) || 0, timelineDuration()));
  app.loopRest = 0;
  app.dirty = true;
}

function setPlaying(playing) {
  if (playing && !app.loop && app.time >= timelineDuration()) app.time = 0;
  if (playing && !app.playing) app.lastTick = performance.now();   // the sign's clock starts now, not at the last frame
  app.playing = playing && timelineDuration() > 0;
  $('play').classList.toggle('playing', app.playing);
  $('play').setAttribute('aria-label', app.playing ? 'Pause' : 'Play');
  app.dirty = true;
}

function setSpeed(x) {
  if (!(Number(x) > 0)) return;
  app.speed = Number(x);
  for (const b of $('speeds').children) b.setAttribute('aria-pressed', String(Number(b.dataset.speed) === app.speed));
}

function stepSpeed(direction) {
  const i = SPEEDS.findIndex((s) => s >= app.speed);
  setSpeed(SPEEDS[Math.max(0, Math.min(SPEEDS.length - 1, (i < 0 ? SPEEDS.length - 1 : i) + direction))]);
}

function setToggle(id, on) {
  $(id).setAttribute('aria-pressed', String(on));
  app[id === 'loop' ? 'loop' : 'showTargets'] = on;
  app.dirty = true;
}

// To the next (previous) key posture of any view: one timeline drives both.
function goToKeyPosture(direction) {
  const starts = app.views.flatMap((r) => (signOf(r)?.key_postures ?? []).map((kp) => kp.start_s)).sort((a, b) => a - b);
  const next = direction > 0 ? starts.find((s) => s > app.time + HELD_EPSILON_S)
    : starts.reverse().find((s) => s < app.time - HELD_EPSILON_S);
  setPlaying(false);
  if (next !== undefined) setTime(next);
}

function stepFrame(direction) {
  const fps = firstSign()?.fps;
  setPlaying(false);
  if (fps > 0) setTime((Math.round(app.time * fps) + direction) / fps);
}

function showHelp(open) {
  $('help').hidden = !open;
  if (open) $('help-close').focus();
}

const KEYS = {
  ' ': () => setPlaying(!app.playing), ArrowLeft: () => goToKeyPosture(-1), ArrowRight: () => goToKeyPosture(1),
  ',': () => stepFrame(-1), '.': () => stepFrame(1), Home: () => setTime(0), End: () => setTime(timelineDuration()),
  '[': () => stepSpeed(-1), ']': () => stepSpeed(1), l: () => setToggle('loop', !app.loop),
  t: () => setToggle('targets', !app.showTargets), 1: () => setCamera('front'), 2: () => setCamera('side'),
  3: () => setCamera('top'), '?': () => showHelp($('help').hidden), Escape: () => showHelp(false),
};

function onKey(event) {
  if (event.ctrlKey || event.metaKey || event.altKey || event.target instanceof HTMLSelectElement) return;
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  if (!KEYS[key] || (!$('help').hidden && key !== '?' && key !== 'Escape')) return;
  event.preventDefault();   // Space would also press the focused button, the arrows scroll
  KEYS[key]();
}

function bindControls() {
  const click = (id, action) => $(id).addEventListener('click', action);
  click('play', () => setPlaying(!app.playing));
  click('prev-kp', () => goToKeyPosture(-1));
  click('next-kp', () => goToKeyPosture(1));
  click('loop', () => setToggle('loop', !app.loop));
  click('targets', () => setToggle('targets', !app.showTargets));
  click('speeds', (event) => setSpeed(event.target.dataset.speed));
  click('help-button', () => showHelp(true));
  click('help-close', () => showHelp(false));
  click('help', (event) => { if (event.target === $('help')) showHelp(false); });
  for (const b of document.querySelectorAll('[data-camera]')) b.addEventListener('click', () => setCamera(b.dataset.camera));
  $('sign-select').addEventListener('change', (event) => selectSign(Number(event.target.value)));
  document.addEventListener('keydown', onKey);
  bindTimeline();
  bindHover();
  new ResizeObserver(resize).observe(app.renderer.domElement);
}

// ---------------------------------------------------------------- watch mode

function showWatchState(connected) {
  const state = !connected ? 'disconnected' : app.status === 'error' ? 'error' : 'live';
  const pill = $('watch-pill');
  pill.hidden = false;
  pill.className = 'watch-pill ' + state;
  pill.textContent = connected ? `${state} · generation ${app.generation}` : state;
  app.connection = state;
}

function showErrorBanner() {
  const all = app.errorDiagnostics ?? [];
  const errors = all.filter((d) => d.severity === 'error');
  $('error-banner').hidden = !app.errorDiagnostics;
  $('error-banner').replaceChildren(
    el('h3', '', `The file does not compile (${errors.length} error${errors.length === 1 ? '' : 's'}): ` +
      (app.views.length ? 'the last good posture stays' : 'nothing to show yet')),
    ...(errors.length ? errors : all).slice(0, 12).map(diagnosticNode));
}

// A generation: the new signers (the camera, the time and the sign kept) or,
// when it failed to compile, its errors over the last good signers.
function applyGeneration(data) {
  const watch = data.watch ?? {};
  app.generation = watch.generation ?? app.generation;
  app.status = watch.status === 'error' ? 'error' : 'ok';
  app.errorDiagnostics = app.status === 'error' ? watch.errors ?? [] : null;
  if (app.status === 'ok' || !app.views.length) {   // data.views is the last good compilation's
    const time = app.time, hadViews = app.views.length > 0;
    loadViews(data);
    setTime(time);
    if (!hadViews && app.views.length && app.renderer) frameSigners();   // the first good one is framed
  }
  showErrorBanner();
}

// Polling, not a socket: the server is `zebc view --watch`'s small one. A gone
// server is no error on the page: it says "disconnected" and retries slower
// and slower (each try is a line in the browser's console).
async function pollWatch() {
  const pollMs = Math.max(50, app.data.watch?.poll_ms ?? 200);
  try {
    const state = await (await fetch('/state', { cache: 'no-store' })).json();
    if (state.generation !== app.generation || (state.status ?? 'ok') !== app.status) {
      const data = await (await fetch('/data.json', { cache: 'no-store' })).json();
      data.watch = { generation: state.generation, status: state.status, ...data.watch };
      applyGeneration(data);
    }
    app.failedPolls = 0;
    showWatchState(true);
  } catch {
    app.failedPolls++;
    showWatchState(false);
  }
  setTimeout(pollWatch, Math.min(5000, pollMs * 2 ** app.failedPolls));
}

// ---------------------------------------------------------------- drawing

// The labels above the signers' heads in compare mode.
function updateViewLabels() {
  const holder = $('view-labels');
  if (app.views.length < 2) return holder.replaceChildren();
  if (holder.children.length !== app.views.length) {
    holder.replaceChildren(...app.views.map((r, v) => el('div', 'view-label', null, el('b', '', laneName(v)), r.view.label)));
  }
  const canvas = app.renderer.domElement;
  app.views.forEach((r, v) => {
    const p = new app.THREE.Vector3(r.group.position.x, app.frame.max.y, 0).project(app.camera);
    Object.assign(holder.children[v].style, { left: `${((p.x + 1) / 2) * canvas.clientWidth}px`, top: `${((1 - p.y) / 2) * canvas.clientHeight}px` });
    holder.children[v].hidden = p.z > 1;
  });
}

// The first frame is the body alone: the targets, the floor and the panel
// follow in the next one (their shaders and DOM would delay it by 100 ms).
function draw() {
  for (const runtime of app.views) {
    poseSigner(runtime, app.time);
    updateMarkers(runtime);
    runtime.markers.visible = app.showTargets && app.ready;
  }
  app.floor.visible = app.ready;
  if (app.ready && panelKey() !== app.panelFor) renderPanel();
  updateClock();
  updateViewLabels();
  app.renderer.render(app.scene, app.camera);
  app.framesDrawn++;
  app.dirty = !app.ready;
  if (!app.ready) {
    app.ready = true;
    app.readyMs = performance.now();
    $('loading').hidden = true;
  }
}

function advance(dt) {
  if (app.loopRest > 0) {
    app.loopRest -= dt;
    if (app.loopRest <= 0) app.time = 0;
    return;
  }
  const duration = timelineDuration();
  app.time = Math.min(duration, app.time + dt * app.speed);
  if (app.time < duration) return;
  if (app.loop) app.loopRest = LOOP_REST_S;
  else setPlaying(false);
}

// Every display frame while playing; when paused, only after a change.
function tick(now) {
  requestAnimationFrame(tick);
  const dt = app.lastTick === null ? 0 : Math.max(0, Math.min(0.1, (now - app.lastTick) / 1000));
  app.lastTick = now;
  if (app.playing) advance(dt);
  stepCameraTween(now);
  if (app.dirty || app.playing) draw();
}

// ---------------------------------------------------------------- start

// three.js and OrbitControls are inline text: modules through Blob URLs,
// OrbitControls' `from 'three'` pointed at three's.
async function loadThree() {
  const url = (text) => URL.createObjectURL(new Blob([text], { type: 'text/javascript' }));
  const threeUrl = url($('zebc-three').textContent);
  const THREE = await import(threeUrl);
  const orbit = $('zebc-orbit').textContent.replace(/from\s*(['"])three\1/g, `from '${threeUrl}'`);
  return { THREE, OrbitControls: (await import(url(orbit))).OrbitControls };
}

// The page's state for tests and scripts (the viewer's contract).
function exposeState() {
  const kps = () => (firstSign()?.key_postures ?? []).map(({ number, start_s, hold_s }) => ({ number, start_s, hold_s }));
  const diagnostics = () => (app.errorDiagnostics ?? viewDiagnostics(app.data))
    .map(({ code, severity, message, location }) => ({ code, severity, message, location }));
  const getters = {
    ready: () => app.ready, readyMs: () => app.readyMs, framesDrawn: () => app.framesDrawn,
    sign: () => firstSign()?.name ?? null, signIndex: () => app.signIndex, signs: () => app.views[0]?.view.signs.map((s) => s.name) ?? [],
    duration_s: timelineDuration, fps: () => firstSign()?.fps ?? null, key_postures: kps,
    time_s: () => app.time, playing: () => app.playing, speed: () => app.speed, loop: () => app.loop,
    keyPosture: () => heldKeyPosture(firstSign(), app.time)?.number ?? null, generation: () => app.generation,
    status: () => app.status, diagnostics, views: () => app.views.length, connection: () => app.connection, error: () => app.error,
    cameraState: () => app.controls && { position: app.camera.position.toArray(), target: app.controls.target.toArray() },
  };
  window.zebcViewer = {
    setTime, play: () => setPlaying(true), pause: () => setPlaying(false), setSpeed, selectSign: (i) => selectSign(i),
    nextKeyPosture: () => goToKeyPosture(1), previousKeyPosture: () => goToKeyPosture(-1), camera: (name) => setCamera(name, false),
  };
  for (const [name, get] of Object.entries(getters)) Object.defineProperty(window.zebcViewer, name, { get, enumerable: true });
}

async function start() {
  exposeState();
  try {
    const data = JSON.parse($('zebc-data').textContent);
    if (data.format !== 'zebc-view') throw new Error(`not zebc-view data: ${data.format}`);
    const { THREE, OrbitControls } = await loadThree();
    app.THREE = THREE;
    createScene();
    if (data.watch) applyGeneration(data); else loadViews(data);
    createRenderer($('scene'), OrbitControls);
    resize();
    frameSigners();
    bindControls();
    setSpeed(1);
    setPlaying(true);
    if (data.watch) {
      showWatchState(true);
      setTimeout(pollWatch, data.watch.poll_ms ?? 200);
    }
    requestAnimationFrame(tick);
  } catch (error) {
    app.error = String(error?.message ?? error);
    $('loading').textContent = `The viewer could not start: ${app.error}`;
    throw error;
  }
}

start();

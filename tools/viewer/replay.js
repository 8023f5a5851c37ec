// aerobat flight replay (docs/viewer.md). Inlined into the page by `aerobat view` after three.js.
//
// The data are in the log's frames: positions and vectors in NED (inertial I), attitudes q_IB (body to
// NED, [w, x, y, z]), plate outlines in the body frame B (x nose, y starboard, z down) relative to the CG.
// The ONE conversion to three.js's y-up world is nedToThree / Q_THREE_NED below.
//
// The page reports its state for tests on <body>: data-loaded, data-frames, data-t (s), data-frame
// (display frame index) and data-q-ib (the drawn airplane's attitude converted back to q_IB, "w x y z").
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// ---- frames: NED -> three.js (x3 = north, y3 = up = -down, z3 = east) ----------------------------------
// A rotation of +90 deg about north: (n, e, d) -> (n, -d, e). Body-frame geometry is drawn in B inside
// an object whose quaternion is Q_THREE_NED * q_IB.
const Q_THREE_NED = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);
const Q_NED_THREE = Q_THREE_NED.clone().invert();
function nedToThree(n, e, d, out = new THREE.Vector3()) { return out.set(n, -d, e); }

const body = document.body;
const $ = (id) => document.getElementById(id);

function fail(message) {
  $('error-text').textContent = message;
  $('error').hidden = false;
  body.dataset.loaded = 'error';
  body.dataset.error = message;
  throw new Error(message);
}

const D = JSON.parse($('replay-data').textContent);
const F = D.frames;
const N = F.t_s.length;
const T0 = F.t_s[0], T1 = F.t_s[N - 1];

// ---- renderer, scene, camera ----------------------------------------------------------------------------
const view = $('view');
let renderer;
try {
  renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
} catch (e) {
  fail('WebGL is not available in this browser: ' + e.message);
}
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1b1f24);
const camera = new THREE.PerspectiveCamera(50, 1, 0.01, 2000);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(3, 10, 5);
scene.add(sun);

// Extent of the flight, in three coordinates.
const box = new THREE.Box3();
const tmp = new THREE.Vector3();
for (let i = 0; i < N; ++i) {
  box.expandByPoint(nedToThree(F.p_I_m[3 * i], F.p_I_m[3 * i + 1], F.p_I_m[3 * i + 2], tmp));
  box.expandByPoint(nedToThree(F.ref_p_I_m[3 * i], F.ref_p_I_m[3 * i + 1], F.ref_p_I_m[3 * i + 2], tmp));
}
const centre = box.getCenter(new THREE.Vector3());
const size = box.getSize(new THREE.Vector3());
const radius = Math.max(1.5, 0.5 * size.length());

// Ground: the plane z_I = 0 with 1 m squares, and north/up/east axes at the origin.
const gridCells = Math.min(400, 2 * Math.ceil(Math.max(Math.abs(box.min.x), Math.abs(box.max.x),
  Math.abs(box.min.z), Math.abs(box.max.z), 4) + 2));
const grid = new THREE.GridHelper(gridCells, gridCells, 0x56606c, 0x323840);
scene.add(grid);
const worldAxes = new THREE.AxesHelper(1.0);  // x red = north, y green = up, z blue = east
scene.add(worldAxes);

// ---- the airplane from its plates -------------------------------------------------------------------------
function plateMeshes(ghost) {
  const group = new THREE.Group();
  for (const s of D.airplane.surfaces) {
    const le = s.le_B_m, te = s.te_B_m, m = le.length / 3;
    const pos = [];
    for (let i = 0; i + 1 < m; ++i) {
      const a = [le[3 * i], le[3 * i + 1], le[3 * i + 2]], b = [le[3 * i + 3], le[3 * i + 4], le[3 * i + 5]];
      const c = [te[3 * i + 3], te[3 * i + 4], te[3 * i + 5]], d = [te[3 * i], te[3 * i + 1], te[3 * i + 2]];
      pos.push(...a, ...b, ...c, ...a, ...c, ...d);
    }
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    geometry.computeVertexNormals();
    // Winding: the front face of a horizontal plate looks along +z_B (down), of a vertical one along -y_B (port).
    const horizontal = s.plate === 'horizontal';
    const front = horizontal ? 0x7a4a10 : 0xc03030;  // bottom brown / port red
    const back = horizontal ? 0xf0a030 : 0x30b050;   // top orange / starboard green
    for (const [side, colour] of [[THREE.FrontSide, front], [THREE.BackSide, back]]) {
      const material = ghost
        // Pushed slightly behind in depth: where the attitudes agree the airplane hides the ghost.
        ? new THREE.MeshLambertMaterial({ color: 0x8fd3ff, transparent: true, opacity: 0.28, side, depthWrite: false,
          polygonOffset: true, polygonOffsetFactor: 2, polygonOffsetUnits: 4 })
        : new THREE.MeshLambertMaterial({ color: colour, side });
      group.add(new THREE.Mesh(geometry, material));
    }
    const outline = [];
    for (let i = 0; i < m; ++i) outline.push(new THREE.Vector3(le[3 * i], le[3 * i + 1], le[3 * i + 2]));
    for (let i = m - 1; i >= 0; --i) outline.push(new THREE.Vector3(te[3 * i], te[3 * i + 1], te[3 * i + 2]));
    group.add(new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(outline),
      new THREE.LineBasicMaterial({ color: ghost ? 0x8fd3ff : 0x111111, transparent: ghost, opacity: ghost ? 0.5 : 1 })));
  }
  if (D.airplane.propeller) {
    const p = D.airplane.propeller;
    const disc = new THREE.Mesh(new THREE.CircleGeometry(p.radius_m, 48).rotateY(Math.PI / 2),
      new THREE.MeshBasicMaterial({ color: ghost ? 0x8fd3ff : 0xcfd6de, transparent: true,
        opacity: ghost ? 0.12 : 0.35, side: THREE.DoubleSide, depthWrite: false }));
    disc.position.set(p.hub_B_m[0], p.hub_B_m[1], p.hub_B_m[2]);
    group.add(disc);
    // Thrust line from the hub to the CG, so the disc is tied to the plates.
    group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(
      [new THREE.Vector3(...p.hub_B_m), new THREE.Vector3(0, 0, 0)]),
      new THREE.LineBasicMaterial({ color: ghost ? 0x8fd3ff : 0x808890 })));
  }
  return group;
}

const airplane = plateMeshes(false);
const cgMarker = new THREE.Mesh(new THREE.SphereGeometry(0.012, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
airplane.add(cgMarker);
const bodyAxes = new THREE.Group();
for (const [dir, colour] of [[[1, 0, 0], 0xff4040], [[0, 1, 0], 0x40d040], [[0, 0, 1], 0x4080ff]]) {
  bodyAxes.add(new THREE.ArrowHelper(new THREE.Vector3(...dir), new THREE.Vector3(), 0.4, colour, 0.06, 0.03));
}
airplane.add(bodyAxes);
scene.add(airplane);
const ghost = plateMeshes(true);
scene.add(ghost);

// ---- reference path, flown path, reference point ---------------------------------------------------------
function pathLine(key, colour) {
  const pts = [];
  for (let i = 0; i < N; ++i) pts.push(nedToThree(F[key][3 * i], F[key][3 * i + 1], F[key][3 * i + 2]));
  return new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: colour }));
}
const refPath = pathLine('ref_p_I_m', 0xf5d142);
const trail = pathLine('p_I_m', 0x9a9a9a);
const refPoint = new THREE.Mesh(new THREE.SphereGeometry(0.05, 16, 12), new THREE.MeshBasicMaterial({ color: 0xf5d142 }));
refPath.renderOrder = 1;  // drawn after the flown path, so it shows where the two coincide
scene.add(trail, refPath, refPoint);

// ---- arrows at the CG (inertial vectors) and the projected wing axis ------------------------------------
// Arrow scales: the 95th percentile of each magnitude over the log is drawn about 1 m long, rounded to
// a 1-2-5 step, and never finer than 1 m per 0.5 m/s or 0.5 m/s^2 (a hover would magnify noise); the
// legend states each scale.
function niceScale(key, factor) {
  const a = F[key], mags = [];
  for (let i = 0; i < N; ++i) mags.push(factor * Math.hypot(a[3 * i], a[3 * i + 1], a[3 * i + 2]));
  mags.sort((x, y) => x - y);
  const p95 = Math.max(mags[Math.floor(0.95 * (N - 1))], factor * 0.5);
  const e = Math.pow(10, Math.floor(Math.log10(p95))), m = p95 / e;
  const unitPerMetre = (m <= 1 ? 1 : m <= 2 ? 2 : m <= 5 ? 5 : 10) * e;  // quantity per metre of arrow
  return 1 / unitPerMetre;
}
const ARROW_M_PER = { velocity: niceScale('v_I_mps', 1), accel: niceScale('a_I_mps2', 1),
  force: niceScale('a_I_mps2', D.meta.mass_kg) };  // m per m/s, per m/s^2, per N
const perMetre = (k) => +(1 / ARROW_M_PER[k]).toPrecision(3);
$('scale-velocity').textContent = `1 m = ${perMetre('velocity')} m/s`;
$('scale-accel').textContent = `1 m = ${perMetre('accel')} m/s\u00b2`;
$('scale-force').textContent = `1 m = ${perMetre('force')} N`;
function arrow(colour) {
  const a = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, colour, 0.08, 0.04);
  scene.add(a);
  return a;
}
const velocityArrow = arrow(0x35c9c9), accelArrow = arrow(0xe455c8), forceArrow = arrow(0xffffff);
function lineSegment(colour) {
  const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
    new THREE.LineBasicMaterial({ color: colour }));
  scene.add(line);
  return line;
}
const wingLine = lineSegment(0xff9a1f), betaLine = lineSegment(0xb070ff);
const WING_HALF_LENGTH_M = 0.7;

// ---- state at time t: linear position, slerped attitude between display frames ---------------------------
const state = { t: T0, i: 0, playing: false, speed: 1, follow: true };
function frameAt(t) {
  let lo = 0, hi = N - 1;
  if (t <= F.t_s[0]) return [0, 0];
  if (t >= F.t_s[N - 1]) return [N - 1, 0];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (F.t_s[mid] <= t) lo = mid; else hi = mid;
  }
  return [lo, (t - F.t_s[lo]) / (F.t_s[lo + 1] - F.t_s[lo])];
}
function vec3At(key, i, f, out = new THREE.Vector3()) {
  const a = F[key], j = Math.min(i + 1, N - 1);
  return out.set(a[3 * i] + f * (a[3 * j] - a[3 * i]), a[3 * i + 1] + f * (a[3 * j + 1] - a[3 * i + 1]),
    a[3 * i + 2] + f * (a[3 * j + 2] - a[3 * i + 2]));
}
function scalarAt(key, i, f) {
  const a = F[key], j = Math.min(i + 1, N - 1);
  return a[i] + f * (a[j] - a[i]);
}
function quatThreeAt(key, i, f) {  // key holds q_IB-like [w, x, y, z] per frame; returned in three's world
  const a = F[key], j = Math.min(i + 1, N - 1);
  const qa = new THREE.Quaternion(a[4 * i + 1], a[4 * i + 2], a[4 * i + 3], a[4 * i]);
  const qb = new THREE.Quaternion(a[4 * j + 1], a[4 * j + 2], a[4 * j + 3], a[4 * j]);
  const q = f > 0 ? qa.slerp(qb, f) : qa;
  return q.premultiply(Q_THREE_NED);
}

function setArrow(a, v_ned, scale, cg3) {
  const v = nedToThree(v_ned.x, v_ned.y, v_ned.z);
  const len = v.length() * scale;
  a.position.copy(cg3);
  if (len < 1e-6) { a.visible = false; return; }
  a.setDirection(v.normalize());
  a.setLength(len, Math.min(0.12, 0.3 * len), Math.min(0.06, 0.15 * len));
}

const fmt = (x, d = 2) => (Math.abs(x) < 0.5 * Math.pow(10, -d) ? 0 : x).toFixed(d);
const lastTarget = new THREE.Vector3();
function apply() {
  const [i, f] = frameAt(state.t);
  state.i = i;
  const p = vec3At('p_I_m', i, f);
  const cg3 = nedToThree(p.x, p.y, p.z);
  airplane.position.copy(cg3);
  airplane.quaternion.copy(quatThreeAt('q_IB', i, f));
  ghost.position.copy(cg3);
  ghost.quaternion.copy(quatThreeAt('qd_IB', i, f));
  const r = vec3At('ref_p_I_m', i, f);
  refPoint.position.copy(nedToThree(r.x, r.y, r.z));

  const v = vec3At('v_I_mps', i, f), a = vec3At('a_I_mps2', i, f);
  const show = (id) => $(id).checked;
  velocityArrow.visible = show('show-velocity');
  accelArrow.visible = show('show-accel');
  forceArrow.visible = show('show-force');
  if (velocityArrow.visible) setArrow(velocityArrow, v, ARROW_M_PER.velocity, cg3);
  if (accelArrow.visible) setArrow(accelArrow, a, ARROW_M_PER.accel, cg3);
  if (forceArrow.visible) setArrow(forceArrow, a.clone().multiplyScalar(D.meta.mass_kg), ARROW_M_PER.force, cg3);
  ghost.visible = show('show-ghost');
  refPath.visible = refPoint.visible = show('show-path');
  trail.visible = show('show-trail');
  bodyAxes.visible = show('show-axes');

  // Projected wing axis: y_B in NED, horizontal part. beta is its heading (from north towards east,
  // docs/control.md sec. 8.2): the direction (cos beta, sin beta, 0) in NED.
  const q_IB = airplane.quaternion.clone().premultiply(Q_NED_THREE);
  const y_I = new THREE.Vector3(0, 1, 0).applyQuaternion(q_IB);
  const beta = Math.atan2(y_I.y, y_I.x), betaRef = scalarAt('ref_beta_rad', i, f);
  const wingOn = show('show-wing');
  wingLine.visible = betaLine.visible = wingOn;
  if (wingOn) {
    for (const [line, b] of [[wingLine, beta], [betaLine, betaRef]]) {
      const dx = Math.cos(b) * WING_HALF_LENGTH_M, dy = Math.sin(b) * WING_HALF_LENGTH_M;
      line.geometry.setFromPoints([nedToThree(p.x - dx, p.y - dy, p.z), nedToThree(p.x + dx, p.y + dy, p.z)]);
    }
  }

  if (state.follow) {  // keep the camera's offset from the airplane
    camera.position.add(tmp.copy(cg3).sub(lastTarget));
    controls.target.copy(cg3);
  }
  lastTarget.copy(cg3);

  const deg = 180 / Math.PI;
  $('r-t').textContent = `${fmt(state.t, 3)} s of ${fmt(T1, 2)} s`;
  $('r-p').textContent = `${fmt(p.x)}, ${fmt(p.y)}, ${fmt(p.z)} m`;
  $('r-v').textContent = `${fmt(v.length())} m/s`;
  $('r-err').textContent = `${fmt(scalarAt('err_m', i, f), 3)} m`;
  $('r-att').textContent = `${fmt(scalarAt('att_err_deg', i, f), 1)} deg`;
  const wrap = (x) => ((x * deg + 540) % 360) - 180;
  $('r-beta').textContent = `${fmt(wrap(beta), 1)} / ${fmt(wrap(betaRef), 1)} deg`;
  $('r-wdot').textContent = `${fmt(scalarAt('wdot_radps2', i, f), 2)} rad/s\u00b2`;
  $('r-thrust').textContent = `${fmt(scalarAt('thrust_N', i, f), 3)} N`;
  $('time-label').textContent = `t = ${fmt(state.t, 2)} s / ${fmt(T1, 2)} s`;
  $('scrub').value = String(state.t);

  body.dataset.t = state.t.toFixed(6);
  body.dataset.frame = String(i);
  body.dataset.qIb = [q_IB.w, q_IB.x, q_IB.y, q_IB.z].map((x) => x.toFixed(7)).join(' ');
  dirty = true;
}

// ---- time-series strip --------------------------------------------------------------------------------------
const S = D.strip;
const strip = $('strip');
const seriesMax = (a) => Math.max(1e-9, ...a);
const ERR_MAX = seriesMax(S.err_max_m), WDOT_MAX = seriesMax(S.wdot_max_radps2);
const STRIP_LEFT_PX = 70, STRIP_RIGHT_PX = 10;
function drawStrip() {
  const dpr = window.devicePixelRatio || 1;
  const w = strip.clientWidth, h = strip.clientHeight;
  if (strip.width !== Math.round(w * dpr)) { strip.width = Math.round(w * dpr); strip.height = Math.round(h * dpr); }
  const g = strip.getContext('2d');
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, w, h);
  const x = (t) => STRIP_LEFT_PX + (w - STRIP_LEFT_PX - STRIP_RIGHT_PX) * (t - T0) / Math.max(T1 - T0, 1e-9);
  const rows = [['position error', 'm', S.err_min_m, S.err_max_m, ERR_MAX, '#f5d142'],
    ['|angular accel.|', 'rad/s\u00b2', S.wdot_min_radps2, S.wdot_max_radps2, WDOT_MAX, '#e455c8']];
  const AXIS_PX = 12;  // time labels below the two rows
  const rowH = (h - AXIS_PX) / 2;
  g.font = '11px system-ui, sans-serif';
  rows.forEach(([name, unit, lo, hi, max, colour], k) => {
    const top = k * rowH + 4, bottom = (k + 1) * rowH - 4;
    const y = (v) => bottom - (bottom - top) * v / max;
    g.fillStyle = '#9aa4b0';
    g.fillText(name, 4, top + 10);
    g.fillText(`${max.toPrecision(3)} ${unit}`, 4, top + 23);
    g.fillText('0', 4, bottom);
    g.strokeStyle = '#323840';
    g.beginPath(); g.moveTo(STRIP_LEFT_PX, bottom + 0.5); g.lineTo(w - STRIP_RIGHT_PX, bottom + 0.5); g.stroke();
    g.strokeStyle = colour;
    g.beginPath();
    for (let b = 0; b < S.t_s.length; ++b) {
      const xb = x(S.t_s[b]);
      g.moveTo(xb, y(lo[b])); g.lineTo(xb, Math.min(y(hi[b]), y(lo[b]) - 1));
    }
    g.stroke();
  });
  const xc = x(state.t);
  g.strokeStyle = '#ffffff';
  g.beginPath(); g.moveTo(xc + 0.5, 0); g.lineTo(xc + 0.5, h - AXIS_PX); g.stroke();
  g.fillStyle = '#9aa4b0';
  g.fillText(`${fmt(T0, 1)} s`, STRIP_LEFT_PX, h - 1);
  const endLabel = `${fmt(T1, 1)} s`;
  g.fillText(endLabel, w - STRIP_RIGHT_PX - g.measureText(endLabel).width, h - 1);
}
function stripSeek(ev) {
  const rect = strip.getBoundingClientRect();
  const u = (ev.clientX - rect.left - STRIP_LEFT_PX) / (rect.width - STRIP_LEFT_PX - STRIP_RIGHT_PX);
  seek(T0 + Math.min(1, Math.max(0, u)) * (T1 - T0));
}
strip.addEventListener('pointerdown', (ev) => { strip.setPointerCapture(ev.pointerId); stripSeek(ev); });
strip.addEventListener('pointermove', (ev) => { if (ev.buttons) stripSeek(ev); });

// ---- controls -------------------------------------------------------------------------------------------------
function seek(t) { state.t = Math.min(T1, Math.max(T0, t)); apply(); }
function setPlaying(on) {
  if (on && state.t >= T1) state.t = T0;
  state.playing = on;
  $('play').innerHTML = on ? '&#10074;&#10074;' : '&#9654;';
  lastWall = performance.now();
}
function setFollow(on) { state.follow = on; $('camera').value = on ? 'follow' : 'fixed'; if (!on) frameAll(); apply(); }
function frameAll() {  // the whole flight in view, seen from the south-east and above
  const distance = 1.1 * radius / Math.sin(0.5 * camera.fov * Math.PI / 180);
  controls.target.copy(centre);
  camera.position.copy(centre).add(new THREE.Vector3(-1.0, 0.8, 1.1).normalize().multiplyScalar(distance));
}
function setHelp(on) { $('help').hidden = !on; }

const scrub = $('scrub');
scrub.min = String(T0); scrub.max = String(T1);
scrub.addEventListener('input', () => seek(parseFloat(scrub.value)));
$('play').addEventListener('click', () => setPlaying(!state.playing));
$('speed').addEventListener('change', () => { state.speed = parseFloat($('speed').value); });
$('camera').addEventListener('change', () => setFollow($('camera').value === 'follow'));
for (const el of document.querySelectorAll('#layers input')) el.addEventListener('change', apply);
$('help-button').addEventListener('click', () => setHelp($('help').hidden));
$('help-close').addEventListener('click', () => setHelp(false));
window.addEventListener('keydown', (ev) => {
  if (ev.target.tagName === 'SELECT') return;
  if (ev.key === ' ') { setPlaying(!state.playing); ev.preventDefault(); }
  else if (ev.key === 'ArrowRight') { seek(state.t + (ev.shiftKey ? 1 : 0.1)); ev.preventDefault(); }
  else if (ev.key === 'ArrowLeft') { seek(state.t - (ev.shiftKey ? 1 : 0.1)); ev.preventDefault(); }
  else if (ev.key === 'f') setFollow(!state.follow);
  else if (ev.key === '?') setHelp($('help').hidden);
  else if (ev.key === 'Escape') setHelp(false);
});
controls.addEventListener('change', () => { dirty = true; });

// ---- texts ------------------------------------------------------------------------------------------------------
const meta = D.meta;
$('title').textContent = meta.title || `${meta.aircraft}: ${meta.log_file}`;
$('help-aircraft').textContent = meta.aircraft;
$('help-data').textContent = `Log ${meta.log_file}: ${meta.log_rows} rows at ${meta.log_rate_hz.toPrecision(4)} Hz, ` +
  `${N} display frames (every ${meta.stride}${meta.stride === 1 ? 'st' : 'th'} row, positions interpolated and ` +
  `attitudes slerped between them). Planform ${meta.planform_file}, fingerprint ${meta.fingerprint}. ` +
  'Frames: inertial NED (north, east, down); body x nose, y starboard, z down.';

// ---- URL hash: #t=12.5&camera=fixed&speed=2&play=1&help=0 ----------------------------------------------------
const hash = new URLSearchParams(location.hash.replace(/^#/, ''));
const hashT = parseFloat(hash.get('t'));
if (hash.has('speed')) { state.speed = parseFloat(hash.get('speed')) || 1; $('speed').value = String(state.speed); }
const startFollow = hash.get('camera') !== 'fixed';
for (const [key, on] of [['show', true], ['hide', false]]) {  // e.g. show=velocity,wing&hide=trail
  for (const name of (hash.get(key) || '').split(',').filter(Boolean)) {
    const box = $('show-' + name);
    if (box) box.checked = on;
  }
}
setHelp(hash.get('help') !== '0' && !hash.has('t'));

// ---- main loop --------------------------------------------------------------------------------------------------
let dirty = true, lastWall = performance.now();
function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  drawStrip();
  dirty = true;
}
window.addEventListener('resize', resize);

// Initial camera: fixed over the whole flight, or following from behind-left and above the start.
frameAll();
state.t = Number.isFinite(hashT) ? Math.min(T1, Math.max(T0, hashT)) : T0;
{
  const [i0, f0] = frameAt(state.t);
  const p0 = vec3At('p_I_m', i0, f0);
  lastTarget.copy(nedToThree(p0.x, p0.y, p0.z));
  if (startFollow) {
    controls.target.copy(lastTarget);
    camera.position.copy(lastTarget).add(new THREE.Vector3(-1.6, 1.1, 1.9));
  }
}
state.follow = startFollow;
$('camera').value = startFollow ? 'follow' : 'fixed';
resize();
apply();
if (hash.get('play') === '1') setPlaying(true);

let reported = false;
renderer.setAnimationLoop(() => {
  const now = performance.now();
  if (state.playing) {
    const t = state.t + (now - lastWall) / 1000 * state.speed;
    if (t >= T1) { state.t = T1; setPlaying(false); } else state.t = t;
    apply();
  }
  lastWall = now;
  controls.update();
  if (dirty) {
    renderer.render(scene, camera);
    drawStrip();
    dirty = false;
    if (!reported) {  // the first frame is drawn: tell tests and users the log is loaded
      reported = true;
      body.dataset.frames = String(N);
      body.dataset.loadMs = performance.now().toFixed(0);
      body.dataset.loaded = 'true';
    }
  }
});

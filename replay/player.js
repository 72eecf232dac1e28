// The replay page of `jist run --replay`: the scene's geometry and the executed motion, played
// in 3-D. Reads the jist-replay/1 document from <script id="jist-replay-data"> (written by
// src/testbed/replay.cc) and draws it with three.js; build.mjs bundles this file and three.js
// into one inline script, so the page makes no request at all.
//
// URL hash (or query) parameters, e.g. run.html#t=2.5 or run.html#key=grasp&mask=robot&static=1:
//   t=SECONDS     show that moment (paused)
//   key=NAME      show a key moment ("grasp", "lift", ...; see the ticks on the slider)
//   mask=robot    the robot flat white, everything else black (what hides the robot hides
//                 it here too), no paths, goals or panels: MuJoCo's segmentation of the robot
//   static=1      no animation loop: draw only when something changes (for screenshots)
//   ui=0, ui=1    hide or show the panels and the controls (a mask hides them unless ui=1)
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { toCreasedNormals } from 'three/examples/jsm/utils/BufferGeometryUtils.js';

// Colours as MuJoCo's OpenGL renderer uses them: lit as they are and written as they come
// out, with no conversion between colour spaces (three.js would light them in linear space).
THREE.ColorManagement.enabled = false;

const data = JSON.parse(document.getElementById('jist-replay-data').textContent);

function readParams() {
  const out = new URLSearchParams(location.search);
  const hash = new URLSearchParams(location.hash.replace(/^#/, ''));
  for (const [k, v] of hash) out.set(k, v);
  return out;
}
const params = readParams();
const maskRole = params.get('mask');          // e.g. "robot"
const staticMode = params.get('static') === '1';
const showUi = params.get('ui') === '1' || (params.get('ui') !== '0' && !maskRole);

// --- the renderer and the camera ---
const canvas = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: !maskRole, preserveDrawingBuffer: true });
renderer.setPixelRatio(maskRole ? 1 : window.devicePixelRatio);
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;  // see ColorManagement above
const scene = new THREE.Scene();
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);  // MuJoCo's world is z-up

const cam = data.camera;
const camera = new THREE.PerspectiveCamera(cam.fovy, 1, cam.znear, cam.zfar);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;

// MuJoCo's free camera (mjv_updateCamera): it looks along
// forward = (cos el cos az, cos el sin az, sin el) at `lookat` from `distance` away; negative
// elevations look down. With up = +z, three.js's lookAt gives the same image axes.
function setMujocoCamera(c) {
  const az = THREE.MathUtils.degToRad(c.azimuth), el = THREE.MathUtils.degToRad(c.elevation);
  const forward = new THREE.Vector3(Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el));
  const target = new THREE.Vector3(...c.lookat);
  camera.position.copy(target).addScaledVector(forward, -c.distance);
  controls.target.copy(target);
  camera.lookAt(target);
  controls.update();
}
setMujocoCamera(cam);

function color(rgb) {
  return new THREE.Color(rgb[0], rgb[1], rgb[2]);
}

// --- lights as the model gives them: MuJoCo's headlight rides with the camera ---
const center = new THREE.Vector3(...data.center);
if (!maskRole) {
  const hl = data.headlight;
  if (hl.active) {
    scene.add(new THREE.AmbientLight(new THREE.Color(...hl.ambient), Math.PI));
    const head = new THREE.DirectionalLight(new THREE.Color(...hl.diffuse), Math.PI);
    head.position.set(0, 0, 1);
    head.target.position.set(0, 0, 0);
    camera.add(head);
    camera.add(head.target);
    scene.add(camera);
  }
  renderer.shadowMap.enabled = data.lights.some((l) => l.castshadow);
  renderer.shadowMap.type = THREE.PCFShadowMap;
  for (const l of data.lights) {
    const lightColor = color(l.diffuse);
    let light;
    if (l.directional) {
      // Along `dir` onto the model's centre, from far enough out to light all of it.
      light = new THREE.DirectionalLight(lightColor, Math.PI);
      const dir = new THREE.Vector3(...l.dir).normalize();
      light.position.copy(center).addScaledVector(dir, -2 * data.extent);
      light.target.position.copy(center);
      scene.add(light.target);
      if (l.castshadow) {
        const s = light.shadow.camera;
        s.left = s.bottom = -data.extent;
        s.right = s.top = data.extent;
        s.near = 0.01 * data.extent;
        s.far = 4 * data.extent;
      }
    } else {
      light = new THREE.PointLight(lightColor, Math.PI, 0, 0);
      light.position.set(...l.pos);
    }
    if (l.castshadow) {
      light.castShadow = true;
      light.shadow.mapSize.set(2048, 2048);
      light.shadow.bias = -0.0005;
      light.shadow.normalBias = 0.002;
    }
    scene.add(light);
    if (l.ambient.some((v) => v > 0)) scene.add(new THREE.AmbientLight(new THREE.Color(...l.ambient), Math.PI));
  }
}

// --- the sky: the skybox's colours up and down, blended by height, around the camera (black
// for a mask) ---
let sky = null;
if (maskRole) {
  scene.background = new THREE.Color(0, 0, 0);
} else {
  const g = new THREE.SphereGeometry(0.5 * cam.zfar, 32, 16);
  g.rotateX(Math.PI / 2);  // poles on z
  const up = color(data.sky[0]), down = color(data.sky[1]);
  const position = g.getAttribute('position');
  const colors = [];
  const c = new THREE.Color();
  for (let i = 0; i < position.count; ++i) {
    c.lerpColors(down, up, 0.5 + (0.5 * position.getZ(i)) / (0.5 * cam.zfar));
    colors.push(c.r, c.g, c.b);
  }
  g.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  sky = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.BackSide, depthWrite: false }));
  sky.renderOrder = -1;
  scene.add(sky);
}

// --- geometry: one group per body, the geoms at their poses in it ---

// An infinite plane (size 0) is drawn as a square this many times the far plane's distance.
const INFINITE_PLANE = 1.0;
function planeHalfSize(s) {
  const big = INFINITE_PLANE * cam.zfar;
  return [s[0] > 0 ? s[0] : big, s[1] > 0 ? s[1] : big];
}

// A plane's texture repeats as MuJoCo repeats it: `repeat` times per metre with texuniform,
// else `repeat` times over the plane's extent, which for an infinite plane is 2 m.
function planeTexture(t, size) {
  const pixels = new Uint8Array(t.width * t.height * 4);
  for (let i = 0; i < t.width * t.height; ++i) {
    pixels.set([t.rgb[3 * i], t.rgb[3 * i + 1], t.rgb[3 * i + 2], 255], 4 * i);
  }
  const tex = new THREE.DataTexture(pixels, t.width, t.height);
  tex.magFilter = THREE.NearestFilter;
  tex.minFilter = THREE.LinearMipmapLinearFilter;
  tex.generateMipmaps = true;
  tex.anisotropy = 8;
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  const half = planeHalfSize(size);
  for (let k = 0; k < 2; ++k) {
    const tile = t.uniform ? 1 / t.repeat[k] : (2 * (size[k] > 0 ? size[k] : 1)) / t.repeat[k];
    tex.repeat.setComponent(k, (2 * half[k]) / tile);
  }
  tex.needsUpdate = true;
  return tex;
}

const meshGeometries = data.meshes.map((m) => {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(m.vert, 3));
  g.setIndex(m.face);
  return toCreasedNormals(g, THREE.MathUtils.degToRad(30));
});

function geomGeometry(geom) {
  const s = geom.size;
  let g;
  switch (geom.type) {
    case 'plane': {
      const half = planeHalfSize(s);
      return new THREE.PlaneGeometry(2 * half[0], 2 * half[1]);
    }
    case 'sphere':
      return new THREE.SphereGeometry(s[0], 32, 16);
    case 'ellipsoid':
      g = new THREE.SphereGeometry(1, 32, 16);
      g.scale(s[0], s[1], s[2]);
      return g;
    case 'capsule':  // three.js's capsules and cylinders stand along y, MuJoCo's along z
      g = new THREE.CapsuleGeometry(s[0], 2 * s[1], 8, 32);
      g.rotateX(Math.PI / 2);
      return g;
    case 'cylinder':
      g = new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 32);
      g.rotateX(Math.PI / 2);
      return g;
    case 'box':
      return new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
    case 'mesh':
      return meshGeometries[geom.mesh];
    default:
      return null;
  }
}

// A mask draws every geom opaque and unlit, as MuJoCo's segmentation rendering does: the
// masked kind white, the rest black, so what stands in front of the robot hides it.
const whiteMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff });
const blackMaterial = new THREE.MeshBasicMaterial({ color: 0x000000 });
function geomMaterial(geom) {
  if (maskRole) return data.bodies[geom.body].role === maskRole ? whiteMaterial : blackMaterial;
  const transparent = geom.rgba[3] < 1;
  const material = new THREE.MeshPhongMaterial({
    color: color(geom.rgba),
    // MuJoCo's specular term is OpenGL's pow(n.h, 128 shininess) with the lights' specular
    // colour (0.3 by default); three.js's Blinn-Phong is normalised by (shininess / 2 + 1).
    specular: new THREE.Color().setScalar((0.3 * geom.specular) / (64 * geom.shininess + 1)),
    shininess: 128 * geom.shininess,
    transparent,
    opacity: geom.rgba[3],
    depthWrite: !transparent,
  });
  if (geom.texture) {
    material.map = planeTexture(geom.texture, geom.size);
    material.color.set(0xffffff);
  }
  return material;
}

const bodyGroups = data.bodies.map((b) => {
  const group = new THREE.Group();
  group.name = b.name;
  group.matrixAutoUpdate = true;
  scene.add(group);
  return group;
});
for (const geom of data.geoms) {
  const geometry = geomGeometry(geom);
  if (!geometry) continue;
  const mesh = new THREE.Mesh(geometry, geomMaterial(geom));
  mesh.position.set(...geom.pos);
  mesh.quaternion.set(geom.quat[1], geom.quat[2], geom.quat[3], geom.quat[0]);
  if (maskRole) {
    // opaque, drawn in any order
  } else if (geom.rgba[3] < 1) {
    mesh.renderOrder = 1;
  } else {
    mesh.castShadow = geom.type !== 'plane';
    mesh.receiveShadow = true;
  }
  bodyGroups[geom.body].add(mesh);
}
for (let b = 0; b < data.bodies.length; ++b) {
  const pose = data.bodies[b].pose;  // bodies that never move
  if (!pose) continue;
  bodyGroups[b].position.set(pose[0], pose[1], pose[2]);
  bodyGroups[b].quaternion.set(pose[4], pose[5], pose[6], pose[3]);
}

// --- the plan: the TCP path it planned, the goal poses, and the TCP's executed trace ---
const overlays = new THREE.Group();
if (!maskRole) scene.add(overlays);
let pathLine = null;
if (data.tcp_path.length >= 6) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(data.tcp_path, 3));
  // Drawn over everything: the path runs through the shelf's boards and the hand.
  pathLine = new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0xffb000, depthTest: false, transparent: true }));
  pathLine.renderOrder = 2;
  overlays.add(pathLine);
}
const motion = data.motion;
const frameCount = motion.time.length;
let traceLine = null;
if (motion.tcp.length >= 6) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(motion.tcp, 3));
  traceLine = new THREE.Line(g, new THREE.LineBasicMaterial({ color: 0x00d0ff }));
  overlays.add(traceLine);
}
function triad(pose, size) {
  const axes = new THREE.AxesHelper(size);
  axes.position.set(pose[0], pose[1], pose[2]);
  axes.quaternion.set(pose[4], pose[5], pose[6], pose[3]);
  return axes;
}
const goals = new THREE.Group();
data.goals.forEach((pose, i) => goals.add(triad(pose, i === data.goal_index ? 0.06 : 0.025)));
overlays.add(goals);

// --- the motion: body poses at each recorded time, interpolated between frames ---
const duration = frameCount > 0 ? motion.time[frameCount - 1] : 0;
const moving = motion.bodies;
const nm = moving.length;
const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();

function frameAt(t) {  // the last frame at or before t
  let lo = 0, hi = frameCount - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (motion.time[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

function poseAt(t) {
  if (frameCount === 0) return;
  const i = frameAt(t);
  const j = Math.min(i + 1, frameCount - 1);
  const span = motion.time[j] - motion.time[i];
  const a = span > 0 ? Math.min(Math.max((t - motion.time[i]) / span, 0), 1) : 0;
  const P = motion.pose;
  for (let k = 0; k < nm; ++k) {
    const oi = (i * nm + k) * 7, oj = (j * nm + k) * 7;
    const group = bodyGroups[moving[k]];
    group.position.set(P[oi] + a * (P[oj] - P[oi]), P[oi + 1] + a * (P[oj + 1] - P[oi + 1]),
                       P[oi + 2] + a * (P[oj + 2] - P[oi + 2]));
    qa.set(P[oi + 4], P[oi + 5], P[oi + 6], P[oi + 3]);
    qb.set(P[oj + 4], P[oj + 5], P[oj + 6], P[oj + 3]);
    group.quaternion.slerpQuaternions(qa, qb, a);
  }
  if (traceLine) traceLine.geometry.setDrawRange(0, i + 1);
}

function phaseAt(t) {
  for (const p of data.phases) if (t >= p.start && t < p.end) return p.phase;
  return data.phases.length ? (t >= duration ? 'done' : data.phases[0].phase) : '';
}

// --- the page's controls ---
const ui = document.getElementById('ui');
const info = document.getElementById('info');
if (!showUi) {
  ui.hidden = true;
  info.hidden = true;
}
const playButton = document.getElementById('play');
const slider = document.getElementById('time');
const readout = document.getElementById('readout');
const speedSelect = document.getElementById('speed');
const bands = document.getElementById('bands');
slider.max = String(duration);
slider.step = 'any';

document.getElementById('title').textContent = data.title;
document.title = `jist replay: ${data.title}`;
const verdict = document.getElementById('verdict');
verdict.textContent = data.verdict.summary;
verdict.className = data.verdict.success ? 'success' : 'failure';
if (data.verdict.image_check !== undefined && data.verdict.image_check !== null) {
  const line = document.getElementById('image-check');
  const c = data.verdict.image_check;
  line.textContent = 'image check: ' + (typeof c === 'string' ? c
      : c.summary || [c.verdict, c.reason].filter(Boolean).join(': ') || JSON.stringify(c));
  line.hidden = false;
}

const phaseColors = {
  settle: '#7a7f87', secure: '#8d6fd1', transit: '#3b82f6', preshape: '#a855f7',
  approach: '#14b8a6', close: '#f59e0b', lift: '#22c55e', hold: '#84cc16',
  lower: '#14b8a6', release: '#f59e0b', retreat: '#22c55e', rest: '#84cc16',
};
for (const p of data.phases) {
  if (!(duration > 0) || p.end <= p.start) continue;
  const band = document.createElement('div');
  band.className = 'band';
  band.style.left = `${(100 * p.start) / duration}%`;
  band.style.width = `${(100 * (p.end - p.start)) / duration}%`;
  band.style.background = phaseColors[p.phase] || '#888';
  band.title = `${p.phase}: ${p.start.toFixed(2)}–${p.end.toFixed(2)} s`;
  band.textContent = p.phase;
  bands.appendChild(band);
}
for (const k of data.keys) {
  if (!(duration > 0)) continue;
  const tick = document.createElement('div');
  tick.className = 'tick';
  tick.style.left = `${(100 * k.time) / duration}%`;
  tick.title = `${k.name} at ${k.time.toFixed(2)} s`;
  bands.appendChild(tick);
}

let time = 0;
let playing = false;
let needsDraw = true;

function setTime(t) {
  time = Math.min(Math.max(Number(t) || 0, 0), duration);
  slider.value = String(time);
  poseAt(time);
  readout.textContent = `${time.toFixed(2)} / ${duration.toFixed(2)} s  ${phaseAt(time)}`;
  needsDraw = true;
  if (staticMode) draw();
}

function setPlaying(on) {
  playing = on && duration > 0;
  if (playing && time >= duration) setTime(0);
  playButton.textContent = playing ? 'pause' : 'play';
  last = performance.now();
  if (playing && staticMode) requestAnimationFrame(tick);
}

playButton.addEventListener('click', () => setPlaying(!playing));
slider.addEventListener('input', () => {
  setPlaying(false);
  setTime(slider.value);
});
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space') {
    e.preventDefault();
    setPlaying(!playing);
  } else if (e.code === 'ArrowRight' || e.code === 'ArrowLeft') {
    setPlaying(false);
    const step = e.code === 'ArrowRight' ? 1 : -1;
    const i = frameAt(time + 1e-9);
    setTime(motion.time[Math.min(Math.max(i + step, 0), frameCount - 1)]);
  }
});
for (const id of ['show-path', 'show-goals']) {
  document.getElementById(id).addEventListener('change', () => {
    const paths = document.getElementById('show-path').checked;
    if (pathLine) pathLine.visible = paths;
    if (traceLine) traceLine.visible = paths;
    goals.visible = document.getElementById('show-goals').checked;
    needsDraw = true;
    if (staticMode) draw();
  });
}
controls.addEventListener('change', () => {
  needsDraw = true;
  if (staticMode) draw();
});
document.getElementById('reset-view').addEventListener('click', () => {
  setMujocoCamera(cam);
  needsDraw = true;
  if (staticMode) draw();
});

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) ||
      canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    needsDraw = true;
  }
}
window.addEventListener('resize', () => {
  resize();
  if (staticMode) draw();
});

function draw() {
  resize();
  if (sky) sky.position.copy(camera.position);  // the sky is at infinity
  renderer.render(scene, camera);
  needsDraw = false;
}

let last = performance.now();
function tick() {
  // The clock, not the frame's timestamp: a slow software renderer may hand out stale ones.
  const now = performance.now();
  if (playing) {
    const speed = Number(speedSelect.value) || 1;
    setTime(time + ((now - last) / 1000) * speed);
    if (time >= duration) setPlaying(false);
  }
  last = now;
  if (needsDraw) draw();
  if (!staticMode || playing) requestAnimationFrame(tick);
}

// Where to start: the URL's time or key moment, else the beginning.
function applyParams(p) {
  const key = p.get('key');
  const k = key ? data.keys.find((x) => x.name === key) : null;
  if (k) setTime(k.time);
  else if (p.has('t')) setTime(Number(p.get('t')));
  else setTime(time);
}
window.addEventListener('hashchange', () => {
  setPlaying(false);
  applyParams(readParams());
});

applyParams(params);
draw();
if (!staticMode) requestAnimationFrame(tick);
// For scripts that drive the page (the tests): the duration, the key moments, a way to seek.
window.jistReplay = { duration, keys: data.keys, setTime, get time() { return time; } };
document.body.dataset.ready = '1';

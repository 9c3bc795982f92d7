// The report's 3-D view of one collision: the monomers of the run's snapshots as lit spheres
// (three.js, one instanced mesh), a time slider over the snapshots, and colouring by body or by
// the energy each monomer's contacts dissipated. Bundled by esbuild into one classic script
// (package.json "build"), because Chromium refuses ES modules from file:// pages and the report
// must work opened straight from its directory.
//
// The data is a classic script too, collision_3d.js beside index.html (python/dustagg/report/
// viewer.py), which sets window.DUSTAGG_COLLISION before this script runs.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

const BODY_COLOURS = [new THREE.Color(0.16, 0.42, 0.70), new THREE.Color(0.93, 0.50, 0.12)];
const NONE_COLOUR = new THREE.Color(0.85, 0.85, 0.85);

function decode(b64, Type) {
  const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  return new Type(bytes.buffer);
}

// A sequential map for energies (light grey for none, then yellow to dark red), on a log scale
// over three decades below the largest value: dissipation per monomer spans orders of magnitude.
const HEAT = [[0.99, 0.93, 0.55], [0.99, 0.55, 0.24], [0.85, 0.19, 0.12], [0.45, 0.0, 0.15]];
function heat(value, vmax, colour) {
  if (!(value > 0) || !(vmax > 0)) return colour.copy(NONE_COLOUR);
  const s = Math.min(1, Math.max(0, 1 + Math.log10(value / vmax) / 3)) * (HEAT.length - 1);
  const i = Math.min(HEAT.length - 2, Math.floor(s));
  const f = s - i;
  const a = HEAT[i], b = HEAT[i + 1];
  return colour.setRGB(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]));
}

function build(root, data) {
  const n = data.n;
  const body = decode(data.body, Uint8Array);
  const frames = data.frames.map((f) => ({
    ...f,
    positions: decode(f.positions, Float32Array),
    dissipation: f.dissipation ? decode(f.dissipation, Float32Array) : null,
  }));
  const finalDissipation = data.dissipation ? decode(data.dissipation.values, Float32Array) : null;

  root.innerHTML = "";
  const canvasBox = document.createElement("div");
  canvasBox.className = "dv-canvas";
  const controlsBox = document.createElement("div");
  controlsBox.className = "dv-controls";
  root.append(canvasBox, controlsBox);

  const slider = document.createElement("input");
  slider.type = "range";
  slider.min = "0";
  slider.max = String(frames.length - 1);
  slider.value = "0";
  slider.step = "1";
  slider.setAttribute("aria-label", "snapshot");
  const timeLabel = document.createElement("span");
  timeLabel.className = "dv-time";
  const colourSelect = document.createElement("select");
  colourSelect.setAttribute("aria-label", "colour by");
  colourSelect.add(new Option("colour by body", "body"));
  if (finalDissipation || frames.some((f) => f.dissipation)) colourSelect.add(new Option("colour by dissipation", "dissipation"));
  const legend = document.createElement("span");
  legend.className = "dv-legend";
  controlsBox.append(slider, timeLabel, colourSelect, legend);

  const width = Math.max(320, canvasBox.clientWidth || 900);
  const height = Math.round(width * 0.6);
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(width, height);
  renderer.setClearColor(0xffffff);
  canvasBox.append(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666677, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(0.5, 0.8, 1.0);
  scene.add(sun);

  // Radii in units of r1 (the data are centred on the initial centre of mass, in r1).
  const radii = data.radius ? decode(data.radius, Float32Array) : null;
  const geometry = new THREE.SphereGeometry(1, 16, 12);
  const material = new THREE.MeshLambertMaterial();
  const mesh = new THREE.InstancedMesh(geometry, material, n);
  mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
  scene.add(mesh);

  // The camera frames every snapshot at once, so the bodies move within a still view.
  const box = new THREE.Box3();
  const p = new THREE.Vector3();
  for (const f of frames) for (let i = 0; i < n; i++) box.expandByPoint(p.fromArray(f.positions, 3 * i));
  const centre = box.getCenter(new THREE.Vector3());
  const size = box.getSize(new THREE.Vector3()).length() + 2;
  const camera = new THREE.PerspectiveCamera(35, width / height, size / 100, size * 10);
  // Looking along -z, the collision axis x to the right (as the report's pictures).
  camera.position.set(centre.x + 0.2 * size, centre.y + 0.3 * size, centre.z + 1.1 * size);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  const m = new THREE.Matrix4();
  const q = new THREE.Quaternion();
  const s = new THREE.Vector3();
  const c = new THREE.Color();
  let frame = 0;
  let colourBy = "body";

  // A snapshot without its own field (e.g. one written before the field existed) shows none.
  const none = new Float32Array(n);
  function dissipationOf(k) {
    return frames[k].dissipation || finalDissipation || none;
  }
  const vmax = (() => {
    let v = 0;
    for (let k = 0; k < frames.length; k++) {
      const d = dissipationOf(k);
      if (d) for (const x of d) v = Math.max(v, x);
    }
    return v;
  })();

  function render() {
    renderer.render(scene, camera);
    root.dataset.drawnFrame = String(frame);
    root.dataset.drawnColour = colourBy;
  }

  function show(k) {
    frame = k;
    const f = frames[k];
    for (let i = 0; i < n; i++) {
      const r = radii ? radii[i] : 1;
      m.compose(p.fromArray(f.positions, 3 * i), q, s.set(r, r, r));
      mesh.setMatrixAt(i, m);
      if (colourBy === "body") mesh.setColorAt(i, body[i] >= 1 && body[i] <= 2 ? BODY_COLOURS[body[i] - 1] : NONE_COLOUR);
      else heat(dissipationOf(k)[i], vmax, c), mesh.setColorAt(i, c);
    }
    mesh.instanceMatrix.needsUpdate = true;
    mesh.instanceColor.needsUpdate = true;
    timeLabel.textContent = `${f.label}: t = ${(f.t_s * 1e6).toPrecision(3)} us (${k + 1} of ${frames.length})`;
    if (colourBy === "body") legend.innerHTML = '<b style="color:#296bb3">body 1</b> <b style="color:#ed801f">body 2</b>';
    else {
      const what = frames[k].dissipation ? "dissipated so far" : finalDissipation ? data.dissipation.label : "(none recorded in this snapshot)";
      legend.textContent = `energy ${what}: ${(vmax / 1e3).toExponential(1)} J (light) to ${vmax.toExponential(1)} J (dark red), grey none`;
    }
    render();
  }

  slider.addEventListener("input", () => show(Number(slider.value)));
  colourSelect.addEventListener("change", () => {
    colourBy = colourSelect.value;
    show(frame);
  });
  controls.addEventListener("change", render);
  show(0);
  return { show, frames: frames.length };
}

function start() {
  const root = document.getElementById("collision-3d");
  if (!root) return;
  const data = window.DUSTAGG_COLLISION;
  if (!data) {
    root.textContent = "The 3-D view has no data: collision_3d.js did not load.";
    return;
  }
  try {
    window.dustaggViewer = build(root, data);
  } catch (e) {
    root.textContent = `The 3-D view needs WebGL, which this browser did not give: ${e.message}`;
    root.dataset.error = String(e.message);
  }
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
else start();

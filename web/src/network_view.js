// The 3D view of one snapshot's force network: every contact as a cylinder between particle
// centres, width following F; the spanning clusters opaque and in colour, everything else faint.
// The cylinders are impostors (contact_impostors.js), one draw for the whole network, and the
// view is drawn only when something changed (orbit, zoom, threshold, resize), so that 100 000
// contacts stay interactive even where WebGL runs on the CPU.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { clustersAt, ROLE_GOUGE } from './percolation.js';
import { ContactImpostors, FAINT_SLOT, pixelSize } from './contact_impostors.js';
import { AxisTriad } from './axis_triad.js';

// The paper's figures: the first spanning cluster red, then blue, gold, green, ...
export const CLUSTER_COLOURS = ['#e6372e', '#3b7ddd', '#e8b523', '#3fae5a', '#9b59d0',
  '#f07f1b', '#20b5b5', '#e055a8', '#8fbf26', '#c9c9c9', '#7b5e3c', '#5a6ee0'];
const FAINT = '#9aa4ae';
const LARGE_NETWORK = 20000; // contacts drawn
const MIN_WIDTH = 0.15;      // the thinnest cylinder, as a fraction of the width at F_max
const FRAME_MARGIN = 1.08;   // the side and top views show the layer and 4 % either side

// The extent in z of what a network touches (particles with their radii, contact ends), relative
// to box lo: the layer from plate to plate when the network spans it. The periodic box can reach
// far above the top plate; the view frames the layer, not the box.
export function layerExtent(net, box) {
  const { position, radius, end } = net;
  let lo = Infinity, hi = -Infinity;
  for (let a = 0; a < radius.length; a++) {
    lo = Math.min(lo, position[3 * a + 2] - radius[a]); hi = Math.max(hi, position[3 * a + 2] + radius[a]);
  }
  for (let k = 2; k < end.length; k += 3) { lo = Math.min(lo, end[k]); hi = Math.max(hi, end[k]); }
  if (!(hi > lo)) return [0, box.hi[2] - box.lo[2]];
  return [lo, hi];
}

// Whether WebGL runs on the CPU (SwiftShader, llvmpipe: a machine without a GPU, or a browser
// that refused it). Asked of a throwaway context, since antialiasing is fixed at creation.
function softwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const ext = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(ext ? ext.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

export class NetworkView {
  constructor(canvas) {
    this.canvas = canvas;
    // Multisampling makes software rasterisation of these thin quads 3-4 times slower, and a
    // pixel ratio above 1 costs the same again; a GPU affords both.
    this.software = softwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: !this.software });
    this.pixelRatio = this.software ? 1 : Math.min(window.devicePixelRatio || 1, 2);
    this.renderer.setPixelRatio(this.pixelRatio);
    this.renderer.setClearColor(0x11151a, 1);
    this.scene = new THREE.Scene();
    // Side and top views are orthographic (lengths read the same everywhere), the 3D view is in
    // perspective.
    this.perspective = new THREE.PerspectiveCamera(30, 1, 0.001, 100);
    this.orthographic = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.001, 100);
    for (const c of [this.perspective, this.orthographic]) { c.up.set(0, 0, 1); this.scene.add(c); }
    this.camera = this.perspective;
    this.orthoHalfHeight = 1;
    this.triad = new AxisTriad();
    this.renderListeners = [];
    this.minWidthFraction = MIN_WIDTH;
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());
    this.controls.addEventListener('start', () => this.setMoving(true));
    this.controls.addEventListener('end', () => this.setMoving(false));
    this.contacts = new ContactImpostors(CLUSTER_COLOURS, FAINT);
    this.meshes = []; this.boxLines = null;
    this.frames = 0;
    this.renderPending = false;
    new ResizeObserver(() => this.resize()).observe(canvas.parentElement);
    this.resize();
  }

  resize() {
    const holder = this.canvas.parentElement;
    const w = Math.max(holder.clientWidth, 10), h = Math.max(holder.clientHeight, 10);
    this.renderer.setSize(w, h, false);
    this.aspect = w / h;
    this.heightCss = h;
    this.perspective.aspect = this.aspect;
    this.perspective.updateProjectionMatrix();
    this.setOrthoFrustum();
    this.contacts.setViewportHeight(h * this.renderer.getPixelRatio());
    this.requestRender();
  }

  setOrthoFrustum() {
    const o = this.orthographic, half = this.orthoHalfHeight;
    o.left = -half * this.aspect; o.right = half * this.aspect; o.top = half; o.bottom = -half;
    o.updateProjectionMatrix();
  }

  // While the view is dragged, a large network on a software renderer is drawn at half the
  // resolution (a quarter of the pixels to shade), so that orbiting stays fluid; the full
  // resolution returns when the drag ends.
  setMoving(moving) {
    const large = this.software && this.drawn && this.drawn.cylinders > LARGE_NETWORK;
    const ratio = moving && large ? 0.5 * this.pixelRatio : this.pixelRatio;
    if (ratio !== this.renderer.getPixelRatio()) {
      this.renderer.setPixelRatio(ratio);
      this.resize();
    }
  }

  requestRender() {
    if (this.renderPending) return;
    this.renderPending = true;
    requestAnimationFrame(() => { this.renderPending = false; this.render(); });
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.triad.render(this.renderer, this.camera);
    this.frames++;
    for (const f of this.renderListeners) f(this);
  }

  onRender(f) { this.renderListeners.push(f); }

  // CSS pixels per scene unit at the point the camera looks at.
  pixelsPerUnit() {
    const camera = this.camera;
    const distance = camera.isOrthographicCamera ? 1 : camera.position.distanceTo(this.controls.target);
    return 1 / (pixelSize(camera, this.heightCss) * distance);
  }

  // A contact's cylinder radius in scene units: half the mean gouge particle radius at F_max, in
  // proportion to F, MIN_WIDTH of that at least.
  cylinderRadius(force) {
    return Math.max(MIN_WIDTH, force / this.meta.f_max_n) * this.maxCylinderRadius * this.scale;
  }

  // Shows a decoded network (data.js decodeNetwork) with its box and metadata.
  setNetwork(meta, net) {
    this.meta = meta; this.net = net;
    for (const m of this.meshes) this.scene.remove(m);
    if (this.boxLines) { this.scene.remove(this.boxLines); this.boxLines.geometry.dispose(); }
    // Scene units: the largest edge of the box over the layer (x, y of the periodic box, z from
    // plate to plate) is 1, centred on the origin.
    const lo = meta.box.lo, hi = meta.box.hi;
    const layer = layerExtent(net, meta.box);
    const len = [hi[0] - lo[0], hi[1] - lo[1], layer[1] - layer[0]];
    this.scale = 1 / Math.max(...len);
    this.centre = [0.5 * len[0], 0.5 * len[1], 0.5 * (layer[0] + layer[1])]; // positions are relative to box lo
    this.boxLength = len;
    const edges = new THREE.EdgesGeometry(new THREE.BoxGeometry(len[0] * this.scale,
      len[1] * this.scale, len[2] * this.scale));
    this.boxLines = new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0x8a96a3 }));
    this.scene.add(this.boxLines);
    this.meshes = this.buildContacts();
    for (const m of this.meshes) this.scene.add(m);
    if (!this.viewName) this.setView('orbit'); // later snapshots keep the camera
  }

  // Each contact runs from its gouge particle's centre to the unwrapped other end (the writer
  // adds the branch vector, so a contact across the periodic boundary sticks out of the box).
  buildContacts() {
    const { position, i, end, force, radius, role } = this.net;
    const count = i.length;
    const sc = this.scale, c0 = this.centre;
    let rSum = 0, rN = 0;
    for (let a = 0; a < radius.length; a++) if (role[a] === ROLE_GOUGE) { rSum += radius[a]; rN++; }
    this.maxCylinderRadius = 0.5 * (rN ? rSum / rN : 1e-3);
    const a = new Float32Array(3 * count), b = new Float32Array(3 * count), r = new Float32Array(count);
    for (let k = 0; k < count; k++) {
      for (let d = 0; d < 3; d++) {
        a[3 * k + d] = (position[3 * i[k] + d] - c0[d]) * sc;
        b[3 * k + d] = (end[3 * k + d] - c0[d]) * sc;
      }
      r[k] = this.cylinderRadius(force[k]);
    }
    return this.contacts.build(a, b, r);
  }

  // Draws the contacts with F >= ft (newtons). mode 'all': spanning clusters in colour, the rest
  // faint; 'spanning': only the contacts of spanning clusters. Returns what was drawn.
  setThreshold(ft, mode) {
    const net = this.net;
    const clusters = clustersAt(net, ft);
    const { rootOf, rank } = clusters;
    const palette = CLUSTER_COLOURS.length;
    let nStrong = 0, nFaint = 0;
    this.contacts.show(clusters.contactsAtOrAbove, (k) => {
      const r = rank.get(rootOf[net.i[k]]);
      if (r === undefined) { nFaint++; return FAINT_SLOT; }
      nStrong++;
      return r % palette;
    }, mode !== 'spanning');
    if (mode === 'spanning') nFaint = 0;
    this.requestRender();
    this.drawn = { spanningCylinders: nStrong, faintCylinders: nFaint, cylinders: nStrong + nFaint,
      spanningClusters: clusters.spanningSizes.length, spanningSizes: clusters.spanningSizes,
      largestCluster: clusters.largest };
    return this.drawn;
  }

  // 'side': looking along +y at the x-z plane (x right, z up); 'top': looking down z at x-y;
  // both orthographic and framing the layer. 'orbit': in perspective, the whole layer in view.
  setView(which) {
    this.viewName = which;
    const [ex, ey, ez] = (this.boxLength || [1, 1, 1]).map((l) => l * (this.scale || 1));
    const d = 3;
    const ortho = which === 'side' || which === 'top';
    this.camera = ortho ? this.orthographic : this.perspective;
    this.controls.object = this.camera;
    this.controls.target.set(0, 0, 0);
    if (ortho) {
      const [w, h] = which === 'side' ? [ex, ez] : [ex, ey];
      this.orthoHalfHeight = 0.5 * FRAME_MARGIN * Math.max(h, w / this.aspect);
      this.orthographic.zoom = 1;
      this.setOrthoFrustum();
      if (which === 'side') this.camera.position.set(0, -d, 0);
      else this.camera.position.set(0, -d * 1e-4, d);
    } else {
      // The nearest distance along `dir` at which every corner of the layer's box is in view.
      const dir = new THREE.Vector3(0.55, -0.75, 0.45).normalize();
      const right = new THREE.Vector3().crossVectors(this.camera.up, dir).normalize();
      const up = new THREE.Vector3().crossVectors(dir, right);
      const tanV = Math.tan(THREE.MathUtils.degToRad(this.perspective.fov / 2)), tanH = tanV * this.aspect;
      let distance = 0;
      for (const c of [-1, 1].flatMap((x) => [-1, 1].flatMap((y) => [-1, 1].map((z) =>
        new THREE.Vector3(0.5 * x * ex, 0.5 * y * ey, 0.5 * z * ez))))) {
        distance = Math.max(distance, c.dot(dir) + FRAME_MARGIN * Math.max(Math.abs(c.dot(up)) / tanV,
          Math.abs(c.dot(right)) / tanH));
      }
      this.camera.position.copy(dir.multiplyScalar(distance));
    }
    this.camera.lookAt(0, 0, 0);
    this.controls.update();
    this.requestRender();
  }

  png() { this.render(); return this.canvas.toDataURL('image/png'); }

  // For measurements: frames per second while orbiting continuously for `seconds`, as a drag
  // (moving) or at full resolution throughout; and frameTimes: one frame split into the script's
  // part (render() returning) and the whole (until the pixels can be read back, i.e. until the
  // GPU or SwiftShader is done).
  measureFps(seconds = 3, moving = false) {
    if (moving) this.setMoving(true);
    return new Promise((resolve) => {
      const t0 = performance.now(); let frames = 0;
      const tick = (t) => {
        this.orbitStep(0.02);
        this.render(); frames++;
        if (t - t0 < seconds * 1000) requestAnimationFrame(tick);
        else { this.setMoving(false); resolve(frames / ((performance.now() - t0) / 1000)); }
      };
      requestAnimationFrame(tick);
    });
  }

  frameTimes(frames = 3) {
    const gl = this.renderer.getContext(), px = new Uint8Array(4);
    let script = 0, total = 0;
    for (let f = 0; f < frames; f++) {
      this.orbitStep(0.02);
      const t0 = performance.now();
      this.render();
      const t1 = performance.now();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      script += t1 - t0; total += performance.now() - t0;
    }
    const info = this.renderer.info.render;
    return { script_ms: script / frames, frame_ms: total / frames, triangles: info.triangles, draw_calls: info.calls };
  }

  orbitStep(angle) {
    const pos = this.camera.position;
    const x = pos.x * Math.cos(angle) - pos.y * Math.sin(angle);
    pos.y = pos.x * Math.sin(angle) + pos.y * Math.cos(angle); pos.x = x;
    this.camera.lookAt(this.controls.target);
  }
}

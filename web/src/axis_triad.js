// The axis triad of the 3D view: x (the shear direction), y and z (the layer normal) as arrows
// in the lower left corner, turning with the camera. Drawn into the same canvas after the
// network, so that the PNG export carries it.
import * as THREE from 'three';

// White, so that no axis is taken for a cluster (the clusters have the colours).
const COLOUR = '#ffffff';
const AXES = [
  { dir: [1, 0, 0], text: 'x shear' },
  { dir: [0, 1, 0], text: 'y' },
  { dir: [0, 0, 1], text: 'z normal' },
];
const TRIAD_CSS_PX = 150; // the corner square, CSS pixels

function label(text) {
  const canvas = document.createElement('canvas');
  canvas.width = 256; canvas.height = 64;
  const ctx = canvas.getContext('2d');
  ctx.font = 'bold 44px system-ui, sans-serif';
  ctx.fillStyle = COLOUR; ctx.textAlign = 'center'; ctx.textBaseline = 'middle';
  ctx.fillText(text, 128, 32);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
  sprite.scale.set(2, 0.5, 1);
  return sprite;
}

export class AxisTriad {
  constructor() {
    this.scene = new THREE.Scene();
    this.camera = new THREE.OrthographicCamera(-2.4, 2.4, 2.4, -2.4, 0.1, 10);
    this.labels = [];
    for (const a of AXES) {
      const dir = new THREE.Vector3(...a.dir);
      this.scene.add(new THREE.ArrowHelper(dir, new THREE.Vector3(), 1, new THREE.Color(COLOUR), 0.3, 0.18));
      const s = label(a.text);
      s.position.copy(dir).multiplyScalar(1.08);
      this.scene.add(s);
      this.labels.push({ sprite: s, dir });
    }
  }

  // Draws the triad in the lower left corner as `view` (the main camera) sees the axes.
  render(renderer, view) {
    this.camera.quaternion.copy(view.quaternion);
    this.camera.position.set(0, 0, 4).applyQuaternion(view.quaternion);
    this.camera.updateMatrixWorld();
    // Each label beyond its arrow's tip, on the side the arrow points to on the screen.
    const toView = this.camera.matrixWorldInverse;
    for (const { sprite, dir } of this.labels) {
      const d = dir.clone().transformDirection(toView);
      const len = Math.hypot(d.x, d.y);
      const [ux, uy] = len > 0.2 ? [d.x / len, d.y / len] : [0, -1];
      // The text fills about 60 % of the label's width: its near end at the tip.
      sprite.center.set(0.5 - 0.3 * ux, 0.5 - 0.5 * uy);
    }
    const size = TRIAD_CSS_PX;
    const full = renderer.getViewport(new THREE.Vector4());
    const ratio = renderer.getPixelRatio();
    renderer.autoClear = false;
    renderer.setViewport(0, 0, size, size);
    renderer.clearDepth();
    renderer.render(this.scene, this.camera);
    renderer.setViewport(full.x / ratio, full.y / ratio, full.z / ratio, full.w / ratio);
    renderer.autoClear = true;
  }
}

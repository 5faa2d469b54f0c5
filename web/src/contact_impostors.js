// Contacts drawn as impostor cylinders: one camera-facing quad per contact (2 triangles), turned
// about the contact axis by the vertex shader and shaded as a cylinder by the fragment shader.
//
// Why not InstancedMesh: software WebGL (SwiftShader, what a machine without a GPU gets) runs an
// instanced draw as one small draw per instance, about 40 us each whatever the geometry, so
// 95 200 instanced cylinders took 3.5 s a frame. Here every contact's four vertices sit in one
// plain vertex buffer, built once per snapshot, and the whole network is two draws (spanning
// clusters, faint rest).
//
// A threshold change rewrites the two index lists (which contacts are drawn opaque, which faint)
// and the colour bytes of the spanning contacts' vertices, never the positions. Software vertex processing
// costs about the same for a vertex that is drawn as for one that is thrown away, hence two index
// lists rather than one list drawn twice.
import * as THREE from 'three';

export const FAINT_SLOT = 255; // colour slot of a contact outside every spanning cluster

// One pixel's size in scene units: at distance 1 from a perspective camera, anywhere for an
// orthographic one; heightPx is the height of the view in pixels.
export function pixelSize(camera, heightPx) {
  const height = camera.isOrthographicCamera ? (camera.top - camera.bottom) / camera.zoom
    : 2 * Math.tan(THREE.MathUtils.degToRad(camera.fov / 2)) / camera.zoom;
  return height / heightPx;
}

// Written for software vertex processing, where both sides of a branch run and every vertex
// costs: world space throughout (the meshes are never moved), one matrix product, the colour as
// an attribute rather than a palette lookup, the light reduced to two numbers per vertex.
const vertexShader = /* glsl */ `
attribute vec4 aStart;  // contact start (scene units); w: cylinder radius
attribute vec3 aEnd;
attribute vec4 aColour; // linear RGB
uniform mat4 uViewProjection;
uniform vec3 uForward;  // the camera's viewing direction
uniform vec3 uLightDir; // towards the light
uniform float uPixel;   // one pixel's size at distance 1 in front of the camera (orthographic: anywhere)
uniform float uOrtho;   // 1 for an orthographic camera: parallel lines of sight, pixel size fixed
varying vec3 vColour;
varying float vAcross;  // -1 .. 1 across the cylinder
varying vec2 vLight;    // the light's direction on the quad's two axes: across, towards the eye
void main() {
  int corner = gl_VertexID % 4; // 0, 1 at the start; 2, 3 at the end; odd on the + side
  vec3 axis = aEnd - aStart.xyz;
  vec3 eyeToMid = uOrtho > 0.5 ? uForward : 0.5 * (aStart.xyz + aEnd) - cameraPosition;
  // Across both the axis and the line of sight, computed from the midpoint so that the four
  // corners agree; a contact seen end-on takes any direction across its axis.
  vec3 side = cross(axis, eyeToMid);
  vec3 fallback = cross(axis, abs(axis.x) < 0.9 * length(axis) ? vec3(1, 0, 0) : vec3(0, 1, 0));
  side = normalize(dot(side, side) > 1e-12 * dot(axis, axis) * dot(eyeToMid, eyeToMid) ? side : fallback);
  vec3 toward = normalize(cross(axis, side)); // faces the eye: (axis x (axis x m)) . m < 0
  vec3 p = corner < 2 ? aStart.xyz : aEnd;
  float across = (corner % 2 == 1) ? 1.0 : -1.0;
  // At least half a pixel either side, so that thin contacts far away do not break up.
  float depth = uOrtho > 0.5 ? 1.0 : max(dot(p - cameraPosition, uForward), 0.0);
  float r = max(aStart.w, 0.5 * uPixel * depth);
  gl_Position = uViewProjection * vec4(p + across * r * side, 1.0);
  vColour = aColour.rgb;
  vAcross = across;
  vLight = vec2(dot(side, uLightDir), dot(toward, uLightDir));
}`;

// The light of the former MeshLambertMaterial: ambient plus one directional light that moves with
// the camera, physically based (irradiance x diffuse / pi), in linear colour, output as sRGB.
// Two programs, not one with a branch: software shading runs both sides of a branch.
const fragmentShader = /* glsl */ `
#include <common>
uniform vec3 uFaint;
uniform float uOpacity;
uniform float uAmbient;
uniform float uDirect;
varying vec3 vColour;
varying float vAcross;
varying vec2 vLight;
void main() {
#ifdef FAINT
  gl_FragColor = vec4(uFaint, uOpacity);
#else
  float s = clamp(vAcross, -1.0, 1.0); // the surface normal is s side + sqrt(1 - s^2) toward
  float dotNL = max(s * vLight.x + sqrt(1.0 - s * s) * vLight.y, 0.0);
  gl_FragColor = vec4(vColour * (uAmbient + uDirect * dotNL) * RECIPROCAL_PI, 1.0);
#endif
  #include <colorspace_fragment>
}`;

// The light sits a little above and right of the camera, as the former scene's light did.
const LIGHT_IN_VIEW = new THREE.Vector3(0.3, 0.6, 3.6).normalize();

function material(faintPass, faint) {
  return new THREE.ShaderMaterial({
    vertexShader, fragmentShader,
    defines: faintPass ? { FAINT: 1 } : {},
    uniforms: {
      uViewProjection: { value: new THREE.Matrix4() },
      uForward: { value: new THREE.Vector3() },
      uLightDir: { value: new THREE.Vector3() },
      uPixel: { value: 1e-3 },
      uOrtho: { value: 0 },
      uFaint: { value: faint },
      uOpacity: { value: 0.16 },
      uAmbient: { value: 0.55 },
      uDirect: { value: 1.6 },
    },
    transparent: faintPass,
    depthWrite: !faintPass,
    side: THREE.DoubleSide, // a contact seen end-on may face either way
  });
}

// Two meshes over the same vertices, each with its own index list: the spanning clusters opaque
// and lit, the rest faint.
export class ContactImpostors {
  constructor(paletteHex, faintHex) {
    // Linear RGB bytes per palette entry, as the vertex colours take them.
    this.palette = paletteHex.map((c) => new THREE.Color(c).toArray().map((v) => Math.round(255 * v)));
    const faint = new THREE.Color(faintHex);
    this.spanningMaterial = material(false, faint);
    this.faintMaterial = material(true, faint);
    this.geometries = [];
    this.spanning = null; this.faint = null;
    this.heightPx = 500;
  }

  // start, end: Float32Array(3 n) in scene units; radius: Float32Array(n), scene units.
  build(start, end, radius) {
    this.dispose();
    const n = radius.length;
    const aStart = new Float32Array(16 * n), aEnd = new Float32Array(12 * n);
    for (let k = 0; k < n; k++) {
      for (let c = 0; c < 4; c++) {
        const v = 4 * k + c;
        aStart[4 * v] = start[3 * k]; aStart[4 * v + 1] = start[3 * k + 1]; aStart[4 * v + 2] = start[3 * k + 2];
        aStart[4 * v + 3] = radius[k];
        aEnd[3 * v] = end[3 * k]; aEnd[3 * v + 1] = end[3 * k + 1]; aEnd[3 * v + 2] = end[3 * k + 2];
      }
    }
    // Shared attribute objects: three.js uploads each buffer once for both geometries.
    const attributes = { aStart: new THREE.BufferAttribute(aStart, 4), aEnd: new THREE.BufferAttribute(aEnd, 3),
      aColour: new THREE.BufferAttribute(new Uint8Array(16 * n), 4, true) };
    this.colour = attributes.aColour;
    this.geometries = [0, 1].map(() => {
      const g = new THREE.BufferGeometry();
      for (const [name, attribute] of Object.entries(attributes)) g.setAttribute(name, attribute);
      g.setIndex(new THREE.BufferAttribute(new Uint32Array(Math.max(6 * n, 6)), 1));
      g.setDrawRange(0, 0);
      return g;
    });
    this.spanning = new THREE.Mesh(this.geometries[0], this.spanningMaterial);
    this.faint = new THREE.Mesh(this.geometries[1], this.faintMaterial);
    for (const m of [this.spanning, this.faint]) {
      m.frustumCulled = false; // no position attribute to bound
      m.onBeforeRender = (renderer, scene, camera) => this.follow(m.material, camera);
    }
    return [this.spanning, this.faint];
  }

  // Draws contacts 0 .. count-1 (the contacts come sorted by F, descending, so F >= F_t is a
  // prefix), contact k in colour slot slotOf(k), or faint where that is FAINT_SLOT; showFaint
  // false leaves the faint ones out.
  show(count, slotOf, showFaint) {
    const colour = this.colour.array, palette = this.palette;
    const [spanningIndex, faintIndex] = this.geometries.map((g) => g.index.array);
    let ns = 0, nf = 0;
    for (let k = 0; k < count; k++) {
      const s = slotOf(k);
      let index, o;
      if (s === FAINT_SLOT) {
        if (!showFaint) continue;
        index = faintIndex; o = 6 * nf++;
      } else {
        const rgb = palette[s];
        for (let c = 16 * k; c < 16 * k + 16; c += 4) {
          colour[c] = rgb[0]; colour[c + 1] = rgb[1]; colour[c + 2] = rgb[2]; colour[c + 3] = 255;
        }
        index = spanningIndex; o = 6 * ns++;
      }
      // Corners 0 1 at the start, 2 3 at the end, odd ones on the + side: triangles 0 2 1 and
      // 1 2 3 wind anticlockwise as the eye sees them.
      const v = 4 * k;
      index[o] = v; index[o + 1] = v + 2; index[o + 2] = v + 1;
      index[o + 3] = v + 1; index[o + 4] = v + 2; index[o + 5] = v + 3;
    }
    const changed = (attribute, length) => {
      attribute.clearUpdateRanges();
      attribute.addUpdateRange(0, length); // only what is drawn
      attribute.needsUpdate = true;
    };
    changed(this.colour, 16 * count);
    this.geometries.forEach((g, q) => {
      const drawn = 6 * (q === 0 ? ns : nf);
      if (drawn) changed(g.index, drawn);
      g.setDrawRange(0, drawn);
    });
  }

  // The camera's uniforms, set before each draw.
  follow(m, camera) {
    const u = m.uniforms;
    u.uViewProjection.value.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
    u.uForward.value.set(0, 0, -1).transformDirection(camera.matrixWorld);
    u.uLightDir.value.copy(LIGHT_IN_VIEW).transformDirection(camera.matrixWorld);
    u.uOrtho.value = camera.isOrthographicCamera ? 1 : 0;
    u.uPixel.value = pixelSize(camera, this.heightPx);
  }

  // The drawing buffer's height in pixels (a pixel's size follows from it and the camera).
  setViewportHeight(heightPx) { this.heightPx = heightPx; }

  dispose() {
    for (const g of this.geometries) g.dispose();
    this.geometries = [];
  }
}

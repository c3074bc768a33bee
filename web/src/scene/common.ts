// Pieces shared by the 3D views: a renderer that may be missing (no WebGL), number labels,
// arrows and triads.

import * as THREE from "three";
import { t } from "../i18n";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

export const AXIS_COLORS = [0xe5484d, 0x30a46c, 0x3e63dd];

export function makeRenderer(host: HTMLElement): THREE.WebGLRenderer | null {
  try {
    const canvas = document.createElement("canvas");
    const gl = canvas.getContext("webgl2", { antialias: true, preserveDrawingBuffer: true });
    if (!gl) throw new Error("no WebGL");
    const renderer = new THREE.WebGLRenderer({ canvas, context: gl as WebGL2RenderingContext, antialias: true, preserveDrawingBuffer: true });
    // drawn at the screen's pixel ratio, sized by the host: the canvas never widens its column
    // (three's setPixelRatio alone would make a 300 px canvas 600 CSS px wide at ratio 2)
    renderer.setPixelRatio(Math.min(3, window.devicePixelRatio || 1));
    renderer.setSize(Math.max(1, host.clientWidth), Math.max(1, host.clientHeight));
    host.append(renderer.domElement);
    return renderer;
  } catch {
    const note = document.createElement("p");
    note.className = "no-webgl";
    note.setAttribute("data-i18n", "noWebgl");
    note.textContent = t("noWebgl");
    host.append(note);
    return null;
  }
}

/** the height of a label on screen, CSS px: legible at any zoom and screen (issue 17, item 14) */
export const LABEL_PX = 13;

/** a sprite with text (a thruster number, an axis name) that always faces the camera and is `px`
 * CSS pixels tall on screen whatever its distance (sizeLabels sets its scale before each frame) */
export function label(text: string, color = "#ffffff", px = LABEL_PX, background = "rgba(20,24,33,0.75)"): THREE.Sprite {
  const canvas = document.createElement("canvas");
  const font = "bold 40px system-ui, sans-serif";
  const measure = canvas.getContext("2d")!;
  measure.font = font; // measure in the font it is drawn in, or long labels are clipped
  const w = Math.max(64, Math.ceil(measure.measureText(text).width) + 28);
  canvas.width = w;
  canvas.height = 64;
  const ctx = canvas.getContext("2d")!;
  ctx.fillStyle = background;
  ctx.beginPath();
  ctx.roundRect?.(2, 6, w - 4, 52, 14);
  if (background !== "transparent") ctx.fill();
  ctx.fillStyle = color;
  ctx.font = font;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillText(text, w / 2, 33);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, transparent: true, sizeAttenuation: false }));
  sprite.renderOrder = 10;
  sprite.userData.label = { text, width: w, fits: measure.measureText(text).width <= w - 8, px, aspect: w / 64 };
  return sprite;
}

/** 1 / tan(fov / 2): a sprite without size attenuation of scale s is s·f/2 of the view's height */
const focal = (camera: THREE.PerspectiveCamera) => camera.zoom / Math.tan((camera.fov * Math.PI) / 360);

/** give every label of `scene` its height in CSS px on a view `heightPx` tall */
export function sizeLabels(scene: THREE.Object3D, camera: THREE.PerspectiveCamera, heightPx: number): void {
  if (!(heightPx > 0)) return;
  const f = focal(camera);
  scene.traverse((o) => {
    const l = o.userData.label as { px: number; aspect: number } | undefined;
    if (!l || !(o instanceof THREE.Sprite)) return;
    const sy = (2 * l.px) / (f * heightPx);
    o.scale.set(sy * l.aspect, sy, 1);
  });
}

/** a label's height on screen, CSS px (for tests) */
export function labelPx(sprite: THREE.Sprite, camera: THREE.PerspectiveCamera, heightPx: number): number {
  return (sprite.scale.y * focal(camera) * heightPx) / 2;
}

export function arrow(dir: THREE.Vector3, origin: THREE.Vector3, length: number, color: number, head = 0.25): THREE.ArrowHelper {
  return new THREE.ArrowHelper(dir.clone().normalize(), origin, length, color, length * head, length * head * 0.6);
}

/** three axes (x red, y green, z blue) with labels; `thin` for a reference frame */
export function triad(length: number, names: [string, string, string], thin = false): THREE.Group {
  const g = new THREE.Group();
  const dirs = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
  dirs.forEach((d, k) => {
    if (thin) {
      const geom = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), d.clone().multiplyScalar(length)]);
      const mat = new THREE.LineDashedMaterial({ color: AXIS_COLORS[k], dashSize: length / 20, gapSize: length / 40 });
      const line = new THREE.Line(geom, mat);
      line.computeLineDistances();
      g.add(line);
    } else {
      g.add(arrow(d, new THREE.Vector3(), length, AXIS_COLORS[k], 0.12));
    }
    const l = label(names[k], thin ? "#c9cdd6" : "#ffffff", LABEL_PX, thin ? "transparent" : "rgba(20,24,33,0.75)");
    l.position.copy(d.clone().multiplyScalar(length * 1.08));
    g.add(l);
  });
  return g;
}

export function disposeTree(obj: THREE.Object3D): void {
  obj.traverse((o) => {
    const m = o as THREE.Mesh;
    m.geometry?.dispose?.();
    const mat = m.material as THREE.Material | THREE.Material[] | undefined;
    if (Array.isArray(mat)) mat.forEach((x) => x.dispose());
    else mat?.dispose?.();
  });
}

/** keep a renderer's canvas the size of its host */
export function watchSize(host: HTMLElement, onResize: (w: number, h: number) => void): void {
  const ro = new ResizeObserver(() => {
    const w = host.clientWidth;
    const h = host.clientHeight;
    if (w > 0 && h > 0) onResize(w, h);
  });
  ro.observe(host);
}

/** mouse/touch orbiting of `camera`, and a canvas that follows its host's size; redraws on both */
export function attachControls(
  renderer: THREE.WebGLRenderer,
  camera: THREE.PerspectiveCamera,
  host: HTMLElement,
  render: () => void,
  options: { pan?: boolean; zoom?: boolean } = {},
): void {
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enablePan = options.pan ?? true;
  controls.enableZoom = options.zoom ?? true;
  controls.addEventListener("change", render);
  watchSize(host, (w, h) => {
    renderer.setPixelRatio(Math.min(3, window.devicePixelRatio || 1));
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  });
}

/** draws a scene at most once per animation frame, however often it is asked to */
export class FrameScheduler {
  private frame = 0;

  constructor(private readonly draw: () => void) {}

  /** draw on the next animation frame */
  request(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.draw();
    });
  }

  /** draw now, dropping a pending frame */
  now(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
    this.draw();
  }
}

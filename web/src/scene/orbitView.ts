// The orbit view: Earth, the initial orbit, the final osculating orbit and the arc flown, in ECI
// (Earth radii). A 20 m change of a 7378 km orbit is invisible at scale: the change can be
// exaggerated, and the view says by how much.

import * as THREE from "three";
import type { Vec3 } from "../model/attitude";
import { type Conic, R_EARTH, conicFromState, conicPoints } from "../model/orbit";
import { type Series, col, stateAt } from "../model/timeseries";
import { attachControls, disposeTree, FrameScheduler, makeRenderer, triad } from "./common";

export class OrbitView {
  private renderer: THREE.WebGLRenderer | null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1.6, 0.01, 1000);
  private content = new THREE.Group();
  private series: Series | null = null;
  private exaggeration = 1;
  private readonly frames = new FrameScheduler(() => this.renderer?.render(this.scene, this.camera));

  constructor(private host: HTMLElement) {
    this.renderer = makeRenderer(host);
    this.scene.background = new THREE.Color(0x05070d);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.2, -3.2, 2.4);
    this.camera.lookAt(0, 0, 0);
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.9));
    const sun = new THREE.DirectionalLight(0xffffff, 2.5);
    sun.position.set(5, -3, 2);
    this.scene.add(sun);
    const earth = new THREE.Mesh(
      new THREE.SphereGeometry(1, 48, 32),
      new THREE.MeshStandardMaterial({ color: 0x2d6cdf, roughness: 0.8, metalness: 0.0 }),
    );
    earth.rotation.x = Math.PI / 2; // the sphere's poles on ECI z
    this.scene.add(earth);
    const grid = new THREE.LineSegments(
      new THREE.WireframeGeometry(new THREE.SphereGeometry(1.002, 12, 8)),
      new THREE.LineBasicMaterial({ color: 0x9cc3ff, transparent: true, opacity: 0.25 }),
    );
    grid.rotation.x = Math.PI / 2;
    this.scene.add(grid, triad(1.6, ["X ECI", "Y ECI", "Z ECI"], true), this.content);
    if (this.renderer) attachControls(this.renderer, this.camera, host, () => this.render());
  }

  setExaggeration(k: number): void {
    this.exaggeration = k;
    this.rebuild();
  }

  show(series: Series | null): void {
    this.series = series;
    this.rebuild();
  }

  private line(points: Vec3[], color: number, width = 1, dashed = false): THREE.Line {
    const geom = new THREE.BufferGeometry().setFromPoints(points.map((p) => new THREE.Vector3(p[0] / R_EARTH, p[1] / R_EARTH, p[2] / R_EARTH)));
    const mat = dashed
      ? new THREE.LineDashedMaterial({ color, dashSize: 0.05, gapSize: 0.04 })
      : new THREE.LineBasicMaterial({ color, linewidth: width });
    const l = new THREE.Line(geom, mat);
    if (dashed) l.computeLineDistances();
    return l;
  }

  private rebuild(): void {
    disposeTree(this.content);
    this.content.clear();
    const s = this.series;
    if (s && s.rows > 0) {
      const first = stateAt(s, 0);
      const last = stateAt(s, s.rows - 1);
      const c0 = conicFromState(first.r, first.v);
      const c1 = conicFromState(last.r, last.v);
      const k = this.exaggeration;
      const shown: Conic = { ...c1, p: c0.p + k * (c1.p - c0.p), e: Math.max(0, c0.e + k * (c1.e - c0.e)) };
      this.content.add(this.line(conicPoints(c0), 0x9aa4b8, 1, true));
      this.content.add(this.line(conicPoints(shown), 0xff9f43, 2));
      const x = col(s, "x_m");
      const y = col(s, "y_m");
      const z = col(s, "z_m");
      const stride = Math.max(1, Math.floor(s.rows / 2000));
      const arc: Vec3[] = [];
      for (let i = 0; i < s.rows; i += stride) arc.push([x[i], y[i], z[i]]);
      arc.push([x[s.rows - 1], y[s.rows - 1], z[s.rows - 1]]);
      this.content.add(this.line(arc, 0xffffff, 3));
      const dot = new THREE.Mesh(new THREE.SphereGeometry(0.03, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
      dot.position.set(last.r[0] / R_EARTH, last.r[1] / R_EARTH, last.r[2] / R_EARTH);
      this.content.add(dot);
    }
    this.host.dataset.exaggeration = String(this.exaggeration);
    this.render();
  }

  render(): void {
    this.frames.request();
  }
}

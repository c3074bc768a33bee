// The orbit view: Earth, the initial orbit, the final osculating orbit and the arc flown, in ECI
// (Earth radii). A 20 m change of a 7378 km orbit is invisible at scale: the change can be
// exaggerated, and the view says by how much. The Earth is NASA's Blue Marble (docs/web.md, the
// orbit view), turned by Greenwich sidereal time at the scenario's epoch plus the time on show,
// so that the ground under the orbit is right, and lit from the Sun's direction at that instant
// (model/sun.ts): the day side, the night side and the terminator between.

import * as THREE from "three";
import type { Vec3 } from "../model/attitude";
import { type Conic, R_EARTH, conicFromState, conicPoints } from "../model/orbit";
import { gmstAtDeg } from "../model/sidereal";
import { sunDirectionAt } from "../model/sun";
import { type Series, col, locate, stateAt } from "../model/timeseries";
import { attachControls, disposeTree, FrameScheduler, makeRenderer, sizeLabels, triad } from "./common";
import { loadEarthImage } from "./earthImage";

/** the words of the orbit labels, from the page (in its language) */
export type OrbitLabeler = (which: "initial" | "final", c: Conic) => string;

export class OrbitView {
  private renderer: THREE.WebGLRenderer | null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1.6, 0.01, 1000);
  private content = new THREE.Group();
  private series: Series | null = null;
  private exaggeration = 1;
  private dot: THREE.Mesh | null = null;
  /** the instant on show (s after the epoch) */
  private time = 0;
  /** the Earth, its poles on ECI z and Greenwich at +x before it is turned by GMST */
  private earth = new THREE.Group();
  private epoch = "2026-01-01T00:00:00Z";
  private labeler: OrbitLabeler = () => "";
  /** the Sun, far along its direction; the night side keeps a little light to stay readable */
  private sun = new THREE.DirectionalLight(0xffffff, 2.2);
  private readonly frames = new FrameScheduler(() => {
    sizeLabels(this.scene, this.camera, this.host.clientHeight);
    this.renderer?.render(this.scene, this.camera);
  });
  /** the orbits' names and heights, under the view: text in a 3D scene lies on the Earth or is
   * cut at the canvas's edge on a phone (issue 17, item 14) */
  readonly legend = document.createElement("ul");

  constructor(private host: HTMLElement) {
    this.renderer = makeRenderer(host);
    this.legend.className = "orbit-legend";
    this.legend.id = "orbit-legend";
    host.after(this.legend);
    this.scene.background = new THREE.Color(0x05070d);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(2.2, -3.2, 2.4);
    this.camera.lookAt(0, 0, 0);
    const material = new THREE.MeshLambertMaterial({ color: 0x2d6cdf });
    this.scene.add(this.sun, new THREE.AmbientLight(0xffffff, 0.35));
    host.dataset.earthTexture = "loading";
    loadEarthImage().then(
      (image) => {
        const texture = new THREE.Texture(image);
        texture.needsUpdate = true;
        texture.colorSpace = THREE.SRGBColorSpace;
        texture.anisotropy = this.renderer?.capabilities.getMaxAnisotropy() ?? 1;
        material.map = texture;
        material.color.set(0xffffff);
        material.needsUpdate = true;
        host.dataset.earthTexture = "loaded";
        this.render();
      },
      () => (host.dataset.earthTexture = "failed"), // the plain blue sphere stays
    );
    // three's sphere has its poles on y and longitude −180° (the image's left edge) on −x: turned
    // a quarter about x, its poles are on z and Greenwich on +x, as ECEF
    const globe = new THREE.Mesh(new THREE.SphereGeometry(1, 96, 48), material);
    globe.rotation.x = Math.PI / 2;
    const grid = new THREE.LineSegments(
      new THREE.WireframeGeometry(new THREE.SphereGeometry(1.002, 12, 8)),
      new THREE.LineBasicMaterial({ color: 0x9cc3ff, transparent: true, opacity: 0.12 }),
    );
    grid.rotation.x = Math.PI / 2;
    this.earth.add(globe, grid);
    this.scene.add(this.earth, triad(1.6, ["X ECI", "Y ECI", "Z ECI"], true), this.content);
    if (this.renderer) attachControls(this.renderer, this.camera, host, () => this.render());
  }

  setExaggeration(k: number): void {
    this.exaggeration = k;
    this.rebuild();
  }

  /** the run on show, the UTC epoch of its t = 0 (ISO 8601) and the words of its labels */
  show(series: Series | null, epoch: string | null, labeler: OrbitLabeler): void {
    this.series = series;
    if (epoch) this.epoch = epoch;
    this.labeler = labeler;
    this.placeSun(0);
    this.rebuild();
  }

  /** turn the Earth to the instant `t_s` after the epoch */
  setTime(t_s: number): void {
    this.time = t_s;
    this.placeSatellite();
    const deg = gmstAtDeg(this.epoch, t_s);
    this.earth.rotation.z = (deg * Math.PI) / 180;
    this.host.dataset.earthRotationDeg = String(deg);
    this.placeSun(t_s);
    this.render();
  }

  /** the satellite at the instant on show, between output rows as the arc is drawn */
  private placeSatellite(): void {
    const s = this.series;
    if (!s || s.rows === 0 || !this.dot) return;
    const { i, f } = locate(col(s, "t_s"), this.time);
    const j = Math.min(s.rows - 1, i + 1);
    const p = ["x_m", "y_m", "z_m"].map((c) => {
      const y = col(s, c);
      return (y[i] + f * (y[j] - y[i])) / R_EARTH;
    });
    this.dot.position.set(p[0], p[1], p[2]);
    this.host.dataset.satellite = JSON.stringify(p.map((x) => Number(x.toFixed(6))));
  }

  private placeSun(t_s: number): void {
    const u = sunDirectionAt(this.epoch, t_s);
    this.sun.position.set(u[0] * 50, u[1] * 50, u[2] * 50);
    this.host.dataset.sunDirection = JSON.stringify(u.map((x) => Number(x.toFixed(6))));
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
      // each orbit named with its heights, in the legend under the view, in the orbit's colour
      const texts = [this.labeler("initial", c0), this.labeler("final", c1)];
      this.legend.replaceChildren(
        ...texts.map((text, k) => {
          const li = document.createElement("li");
          li.className = k ? "final" : "initial";
          li.textContent = text;
          return li;
        }),
      );
      this.host.dataset.orbitLabels = JSON.stringify(texts);
      const x = col(s, "x_m");
      const y = col(s, "y_m");
      const z = col(s, "z_m");
      const stride = Math.max(1, Math.floor(s.rows / 2000));
      const arc: Vec3[] = [];
      for (let i = 0; i < s.rows; i += stride) arc.push([x[i], y[i], z[i]]);
      arc.push([x[s.rows - 1], y[s.rows - 1], z[s.rows - 1]]);
      this.content.add(this.line(arc, 0xffffff, 3));
      // the satellite, at the time on show (the slider and Play move it)
      this.dot = new THREE.Mesh(new THREE.SphereGeometry(0.03, 12, 8), new THREE.MeshBasicMaterial({ color: 0xffffff }));
      this.content.add(this.dot);
      this.placeSatellite();
    } else this.dot = null;
    if (!s || s.rows === 0) this.legend.replaceChildren();
    this.host.dataset.exaggeration = String(this.exaggeration);
    this.render();
  }

  render(): void {
    this.frames.request();
  }
}

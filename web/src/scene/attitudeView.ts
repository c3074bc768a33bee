// The 3D view of the CubeSat against the LVLH triad (thesis Figures 55 and 59, better): the box
// with its numbered thrusters, a plume on each one firing, the body triad and the LVLH triad.
// The scene's world axes are LVLH (x along track, y against the orbit normal, z to Earth), so the
// body's quaternion relative to LVLH is the object's quaternion.

import * as THREE from "three";
import type { Quat, Vec3 } from "../model/attitude";
import { cube8 } from "../model/layout";
import { arrow, attachControls, disposeTree, FrameScheduler, label, labelPx, makeRenderer, sizeLabels, triad } from "./common";

export class AttitudeView {
  private renderer: THREE.WebGLRenderer | null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  private body = new THREE.Group();
  private plumes = new Map<number, THREE.Object3D>();
  private q: Quat = [1, 0, 0, 0];
  private readonly frames = new FrameScheduler(() => {
    sizeLabels(this.scene, this.camera, this.host.clientHeight);
    this.renderer?.render(this.scene, this.camera);
  });
  private size = "";

  constructor(private host: HTMLElement) {
    this.renderer = makeRenderer(host);
    this.scene.background = new THREE.Color(0x0f1320);
    this.camera.up.set(0, 0, -1); // away from Earth is up on the screen
    this.camera.position.set(-2.3, 2.6, -1.6);
    this.camera.lookAt(0, 0, 0);
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(-2, 3, -4);
    this.scene.add(sun);
    this.scene.add(triad(1.25, ["x LVLH", "y LVLH", "z LVLH"], true));
    this.scene.add(this.body);
    this.setBox([0.1, 0.1, 0.1]);
    if (this.renderer) attachControls(this.renderer, this.camera, host, () => this.render(), { pan: false });
  }

  /** rebuild the box for edges x, y, z (m), scaled so the longest is 1 */
  setBox(size: Vec3): void {
    const ok = size.every((s) => Number.isFinite(s) && s > 0);
    const edges = (ok ? size : [0.1, 0.1, 0.1]) as Vec3;
    if (edges.join() === this.size) return;
    this.size = edges.join();
    disposeTree(this.body);
    this.body.clear();
    this.plumes.clear();
    const k = 1 / Math.max(...edges);
    const [bx, by, bz] = edges.map((e) => e * k);
    const box = new THREE.Mesh(
      new THREE.BoxGeometry(bx, by, bz),
      new THREE.MeshStandardMaterial({ color: 0x9aa4b8, metalness: 0.3, roughness: 0.55, transparent: true, opacity: 0.88 }),
    );
    this.body.add(box);
    this.body.add(new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry), new THREE.LineBasicMaterial({ color: 0x1d2433 })));
    // a solar-panel face on +x so the attitude reads at a glance
    const face = new THREE.Mesh(new THREE.PlaneGeometry(by * 0.8, bz * 0.8), new THREE.MeshStandardMaterial({ color: 0x2747a8, side: THREE.DoubleSide }));
    face.rotation.y = Math.PI / 2;
    face.position.x = bx / 2 + 0.002;
    this.body.add(face);
    this.body.add(triad(0.95, ["x roll", "y pitch", "z yaw"]));
    for (const th of cube8(edges)) {
      const p = new THREE.Vector3(...th.position).multiplyScalar(k);
      const d = new THREE.Vector3(...th.direction);
      const out = p.clone().normalize().multiplyScalar(0.09);
      const tag = label(String(th.id), "#ffd166");
      tag.position.copy(p.clone().add(out));
      this.body.add(tag);
      const nozzle = new THREE.Mesh(new THREE.SphereGeometry(0.025, 12, 8), new THREE.MeshStandardMaterial({ color: 0xffd166 }));
      nozzle.position.copy(p);
      this.body.add(nozzle);
      // the plume leaves against the force on the vehicle; the arrow shows the force
      const plume = new THREE.Group();
      const jet = new THREE.Group();
      const cone = new THREE.Mesh(
        new THREE.ConeGeometry(0.06, 0.4, 20, 1, true),
        new THREE.MeshBasicMaterial({ color: 0xff8a3d, transparent: true, opacity: 0.75, side: THREE.DoubleSide }),
      );
      cone.position.y = 0.2; // apex at the nozzle, opening along the jet
      cone.rotation.x = Math.PI;
      jet.add(cone);
      jet.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.clone().negate());
      plume.add(jet);
      plume.add(arrow(d, new THREE.Vector3(), 0.3, 0xffd166));
      plume.position.copy(p);
      plume.visible = false;
      this.body.add(plume);
      this.plumes.set(th.id, plume);
    }
    this.apply();
  }

  setOrientation(q: Quat): void {
    this.q = q;
    this.apply();
  }

  orientation(): Quat {
    return [...this.q] as Quat;
  }

  setFiring(ids: number[]): void {
    for (const [id, plume] of this.plumes) plume.visible = ids.includes(id);
    this.render();
  }

  private apply(): void {
    const [w, x, y, z] = this.q;
    this.body.quaternion.set(x, y, z, w);
    this.host.dataset.quaternion = this.q.map((v) => v.toFixed(6)).join(",");
    this.render();
  }

  render(): void {
    this.frames.request();
  }

  /** the scene's text labels and whether each fits its texture (for tests: "y pitch" once
   * showed as "/ pitcł") */
  labels(): { text: string; fits: boolean; px: number }[] {
    const out: { text: string; fits: boolean; px: number }[] = [];
    sizeLabels(this.scene, this.camera, this.host.clientHeight);
    this.scene.traverse((o) => {
      const text = o.userData.label?.text as string | undefined;
      const image = ((o as THREE.Sprite).material as THREE.SpriteMaterial | undefined)?.map?.image as HTMLCanvasElement | undefined;
      if (!text || !image) return;
      const ctx = document.createElement("canvas").getContext("2d")!;
      ctx.font = "bold 40px system-ui, sans-serif";
      out.push({ text, fits: ctx.measureText(text).width <= image.width - 8, px: labelPx(o as THREE.Sprite, this.camera, this.host.clientHeight) });
    });
    return out;
  }

  /** draw now (for measurements: the frame is on screen when this returns) */
  renderNow(): void {
    this.frames.now();
  }
}

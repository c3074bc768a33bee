// A small 3D sketch of the thruster layout (docs/conventions.md): the box, each thruster's number and
// the force it applies, green when its switch is on.

import * as THREE from "three";
import type { Vec3 } from "../model/attitude";
import { cube8 } from "../model/layout";
import { arrow, attachControls, disposeTree, FrameScheduler, label, makeRenderer, sizeLabels, triad } from "./common";

export class LayoutSketch {
  private renderer: THREE.WebGLRenderer | null;
  private scene = new THREE.Scene();
  private camera = new THREE.PerspectiveCamera(38, 1.5, 0.01, 100);
  private group = new THREE.Group();
  private size: Vec3 = [0.1, 0.1, 0.1];
  private enabled: number[] = [];
  private readonly frames = new FrameScheduler(() => {
    sizeLabels(this.scene, this.camera, this.host.clientHeight);
    this.renderer?.render(this.scene, this.camera);
  });

  constructor(private host: HTMLElement) {
    this.renderer = makeRenderer(host);
    this.scene.background = new THREE.Color(0x151a28);
    this.camera.up.set(0, 0, -1);
    this.camera.position.set(-1.9, 1.75, -1.25);
    this.camera.lookAt(0, 0, 0);
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.8));
    const light = new THREE.DirectionalLight(0xffffff, 2);
    light.position.set(-2, 3, -4);
    this.scene.add(light, this.group);
    if (this.renderer) attachControls(this.renderer, this.camera, host, () => this.render(), { pan: false, zoom: false });
    this.rebuild();
  }

  update(size: Vec3, enabled: number[]): void {
    const ok = size.every((s) => Number.isFinite(s) && s > 0);
    const next = (ok ? size : this.size) as Vec3;
    if (next.join() === this.size.join() && enabled.join() === this.enabled.join()) return;
    this.size = next;
    this.enabled = enabled.slice();
    this.rebuild();
  }

  private rebuild(): void {
    disposeTree(this.group);
    this.group.clear();
    const k = 1 / Math.max(...this.size);
    const [bx, by, bz] = this.size.map((e) => e * k);
    const box = new THREE.Mesh(
      new THREE.BoxGeometry(bx, by, bz),
      new THREE.MeshStandardMaterial({ color: 0x8891a5, transparent: true, opacity: 0.45 }),
    );
    this.group.add(box, new THREE.LineSegments(new THREE.EdgesGeometry(box.geometry), new THREE.LineBasicMaterial({ color: 0xdde3ee })));
    this.group.add(triad(0.8, ["x", "y", "z"]));
    for (const th of cube8(this.size)) {
      const on = this.enabled.includes(th.id);
      const p = new THREE.Vector3(...th.position).multiplyScalar(k);
      const d = new THREE.Vector3(...th.direction);
      this.group.add(arrow(d, p, 0.45, on ? 0x3ddc84 : 0x7c8498, 0.3));
      const tag = label(String(th.id), on ? "#3ddc84" : "#ffd166");
      tag.position.copy(p.clone().add(p.clone().normalize().multiplyScalar(0.14)));
      this.group.add(tag);
    }
    this.render();
  }

  private render(): void {
    this.frames.request();
  }
}

// The Orbit tab: the run's orbit in 3D around the Earth, with a radial exaggeration.

import { OrbitView } from "../../scene/orbitView";
import { h } from "../../ui/dom";
import type { RunStore } from "./state";

export class OrbitPanel {
  readonly el: HTMLElement;
  private host = h("div", { class: "orbit3d", id: "orbit3d" });
  private view: OrbitView | null = null;

  constructor(store: RunStore) {
    const exaggerate = h(
      "select",
      { id: "orbit-exaggeration", "aria-labelledby": "orbit-exaggeration-label" },
      ...[1, 100, 1000, 10000, 100000].map((k) => h("option", { value: k }, String(k))),
    );
    exaggerate.addEventListener("change", () => this.view?.setExaggeration(Number(exaggerate.value)));
    this.el = h(
      "div",
      { class: "orbit-panel" },
      h("p", { class: "hint", i18n: "orbitHint" }),
      h("label", { class: "inline" }, h("span", { id: "orbit-exaggeration-label", i18n: "orbitExaggerate" }), exaggerate),
      this.host,
    );
    store.on(["loaded", "tab"], (s) => {
      if (s.tab !== "orbit") return;
      this.view ??= new OrbitView(this.host); // WebGL only once the tab is opened
      this.view.show(s.loaded?.series ?? null);
    });
  }
}

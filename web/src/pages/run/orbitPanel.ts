// The Orbit tab: the run's orbit in 3D around the Earth, with a radial exaggeration, and
// beside it the ground track on a map; both follow the time on show.

import { lang, t } from "../../i18n";
import { fmt, localeOf } from "../../model/format";
import { type Conic, heightsKm } from "../../model/orbit";
import { GroundTrackView } from "../../scene/groundTrackView";
import { OrbitView } from "../../scene/orbitView";
import { h } from "../../ui/dom";
import type { RunStore } from "./state";

/** "initial orbit: perigee 1000.0 km · apogee 1000.0 km", in the page's language */
function orbitWords(which: "initial" | "final", c: Conic): string {
  const { perigee_km, apogee_km } = heightsKm(c);
  const locale = localeOf(lang());
  return t(which === "initial" ? "orbitInitial" : "orbitFinal", { p: fmt(perigee_km, 1, locale), a: fmt(apogee_km, 1, locale) });
}

export class OrbitPanel {
  readonly el: HTMLElement;
  private host = h("div", { class: "orbit3d", id: "orbit3d" });
  private view: OrbitView | null = null;
  private mapHost = h("div", { class: "ground-track", id: "ground-track" });
  private map: GroundTrackView | null = null;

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
      h(
        "div",
        { class: "orbit-views" },
        h("div", { class: "orbit3d-frame" }, this.host),
        h(
          "figure",
          { class: "ground-track-frame", "aria-labelledby": "ground-track-title" },
          h("figcaption", {}, h("h3", { id: "ground-track-title", i18n: "groundTrackTitle" }), h("p", { class: "hint", i18n: "groundTrackHint" })),
          this.mapHost,
        ),
      ),
    );
    store.on(["loaded", "tab", "lang"], (s) => {
      if (s.tab !== "orbit") return;
      this.view ??= new OrbitView(this.host); // WebGL only once the tab is opened
      this.view.show(s.loaded?.series ?? null, s.loaded?.epoch ?? null, orbitWords);
      this.view.setTime(s.loaded ? s.time : 0);
      this.map ??= new GroundTrackView(this.mapHost);
      this.map.show(s.loaded?.series ?? null);
      this.map.setTime(s.loaded ? s.time : 0);
    });
    store.on(["time"], (s) => {
      if (s.tab !== "orbit") return;
      this.view?.setTime(s.loaded ? s.time : 0);
      this.map?.setTime(s.loaded ? s.time : 0);
    });
  }
}

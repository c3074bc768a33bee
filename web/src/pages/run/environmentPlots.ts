// The environment's plots under the Plots tab (density, |B|, accelerations by force), each
// shown only for a run with its columns, and the caption of the eclipse bands every time plot
// shades.

import { type EnvironmentHosts, forceNames, hasDensity, hasField, plotEnvironment } from "../../plots/environmentPlots";
import { purge } from "../../plots/plots";
import { eclipseIntervals } from "../../model/eclipse";
import type { Series } from "../../model/timeseries";
import { col } from "../../model/timeseries";
import { h } from "../../ui/dom";
import { plotFrame } from "../../ui/plotFrame";
import { drawWhilePlotsShow } from "./plotsShown";
import type { RunStore } from "./state";

const hasEclipse = (s: Series): boolean => !!s.data["eclipse"] && eclipseIntervals(col(s, "t_s"), s.data["eclipse"]).length > 0;

export class EnvironmentPlots {
  readonly el: HTMLElement;
  readonly hosts: EnvironmentHosts = {
    density: h("div", { class: "plot", id: "plot-density" }),
    field: h("div", { class: "plot", id: "plot-field" }),
    forces: h("div", { class: "plot", id: "plot-forces" }),
  };
  /** the key of the bands: shown when the run spent some of its time in the shadow */
  readonly caption = h(
    "p",
    { class: "eclipse-caption", id: "eclipse-caption", hidden: true },
    h("span", { class: "swatch umbra", "aria-hidden": "true" }),
    h("span", { class: "swatch penumbra", "aria-hidden": "true" }),
    h("span", { i18n: "eclipseCaption" }),
  );

  constructor(store: RunStore) {
    const frames = {
      density: plotFrame(this.hosts.density, "plotDensity"),
      field: plotFrame(this.hosts.field, "plotField"),
      forces: plotFrame(this.hosts.forces, "plotForces"),
    };
    this.el = h("div", { class: "plots-grid environment-plots", hidden: true }, frames.density, frames.field, frames.forces);
    store.on(["loaded"], (s) => {
      const series = s.loaded?.series ?? null;
      frames.density.hidden = !series || !hasDensity(series);
      frames.field.hidden = !series || !hasField(series);
      frames.forces.hidden = !series || forceNames(series).length === 0;
      this.el.hidden = frames.density.hidden && frames.field.hidden && frames.forces.hidden;
      this.caption.hidden = !series || !hasEclipse(series);
    });
    drawWhilePlotsShow(store, (s) => (s.loaded && !this.el.hidden ? plotEnvironment(this.hosts, s.loaded.series) : purge(this.hosts.density, this.hosts.field, this.hosts.forces)));
  }
}

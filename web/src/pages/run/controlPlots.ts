// The control plots under the Plots tab: shown only for a run with control columns.

import { type ControlHosts, hasControl, plotControl } from "../../plots/controlPlots";
import { purge } from "../../plots/plots";
import { h } from "../../ui/dom";
import { plotFrame } from "../../ui/plotFrame";
import { drawWhilePlotsShow } from "./plotsShown";
import type { Loaded, RunStore } from "./state";

const shown = (run: Loaded | null): run is Loaded => !!run && hasControl(run.series);

export class ControlPlots {
  readonly el: HTMLElement;
  readonly hosts: ControlHosts = {
    torque: h("div", { class: "plot", id: "plot-torque" }),
    error: h("div", { class: "plot", id: "plot-atterror" }),
  };

  constructor(store: RunStore) {
    this.el = h("div", { class: "plots-grid control-plots", hidden: true }, plotFrame(this.hosts.torque, "plotTorque"), plotFrame(this.hosts.error, "plotAttError"));
    store.on(["loaded"], (s) => void (this.el.hidden = !shown(s.loaded)));
    drawWhilePlotsShow(store, (s) => (shown(s.loaded) ? plotControl(this.hosts, s.loaded.series) : purge(this.hosts.torque, this.hosts.error)));
  }
}

// The Plots tab: the run's five plots against time, empty (as the thesis's "Resetear" leaves
// them) before a run. Drawn when shown: a hidden tab is drawn when it is opened.

import { plotEmpty, plotRun } from "../../plots/plots";
import { h } from "../../ui/dom";
import { runPlotFrames, runPlotHosts } from "../../ui/plotFrame";
import type { RunForm } from "./form";
import { drawWhilePlotsShow } from "./plotsShown";
import type { RunStore } from "./state";

export class PlotsPanel {
  readonly el: HTMLElement;
  readonly hosts = runPlotHosts("plot");

  constructor(store: RunStore, form: RunForm) {
    this.el = h("div", { class: "plots-grid" }, ...runPlotFrames(this.hosts));
    drawWhilePlotsShow(store, (s) => (s.loaded ? plotRun(this.hosts, s.loaded.series) : plotEmpty(this.hosts, form.duration())));
  }
}

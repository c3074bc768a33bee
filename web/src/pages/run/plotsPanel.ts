// The Plots tab: the run's five plots against time, empty (as the thesis's "Resetear" leaves
// them) before a run. Drawn when shown: a hidden tab is drawn when it is opened.

import { plotEmpty, plotRun } from "../../plots/plots";
import { h } from "../../ui/dom";
import { runPlotFrames, runPlotHosts } from "../../ui/plotFrame";
import type { RunForm } from "./form";
import type { RunStore } from "./state";

export class PlotsPanel {
  readonly el: HTMLElement;
  readonly hosts = runPlotHosts("plot");
  private dirty = true;

  constructor(
    private store: RunStore,
    private form: RunForm,
  ) {
    this.el = h("div", { class: "plots-grid" }, ...runPlotFrames(this.hosts));
    store.on(["loaded", "lang", "plotlyReady"], () => {
      this.dirty = true;
      return this.draw();
    });
    store.on(["tab"], () => this.draw());
  }

  private async draw(): Promise<void> {
    const s = this.store.get();
    if (!this.dirty || s.tab !== "plots" || !s.plotlyReady) return;
    this.dirty = false;
    if (s.loaded) await plotRun(this.hosts, s.loaded.series);
    else await plotEmpty(this.hosts, this.form.duration());
  }
}

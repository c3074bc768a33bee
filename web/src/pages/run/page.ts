// The run page: the thesis's app (thesis chapter 5) and more. Parameters and thrusters on the
// left; Simulate, progress, results and the 3D orientation on the right; plots, the orbit, the
// model comparison and the history in tabs below. This file only builds and wires the panels.

import { type Scenario, api } from "../../api/client";
import { exportUrls } from "../../api/exports";
import { lang, onLang } from "../../i18n";
import { col } from "../../model/timeseries";
import { loadPlotly } from "../../plots/plots";
import { h } from "../../ui/dom";
import { ResultsPanel } from "../../ui/results";
import { Tabs } from "../../ui/tabs";
import type { Page } from "../page";
import { ActionsPanel } from "./actions";
import { ComparePanel } from "./comparePanel";
import { ControlPanel } from "./controlPanel";
import { ControlPlots } from "./controlPlots";
import { EnvironmentPlots } from "./environmentPlots";
import { RunForm } from "./form";
import { HistoryTab } from "./historyTab";
import { OrbitPanel } from "./orbitPanel";
import { PairPanel } from "./pairPanel";
import { PlotsPanel } from "./plotsPanel";
import { type RunStore, type TabId, runStore } from "./state";
import { Toolbar } from "./toolbar";
import { UrlState } from "./urlState";
import { ViewCard } from "./viewCard";

export class RunPage implements Page {
  readonly tools: HTMLElement;
  readonly el: HTMLElement;
  private store: RunStore = runStore(lang());
  private form = new RunForm(this.store);
  private control = new ControlPanel(this.store);
  private actions = new ActionsPanel(this.store, this.form);
  private viewCard = new ViewCard(this.store, this.form);
  private toolbar = new Toolbar(this.store, this.form, this.actions);
  private url = new UrlState(this.store, this.form);

  constructor() {
    const results = new ResultsPanel();
    this.store.on(["loaded", "lang"], (s) => {
      const run = s.loaded;
      // a plot's file is named after the run on show (plots/plots.ts, exportFileName)
      if (run) this.el.dataset.exportName = String(run.summary.name ?? run.id);
      else delete this.el.dataset.exportName;
      if (!run) return results.clear();
      const id = run.id;
      results.show(run.summary, col(run.series, "a_m")[0], {
        csv: api.downloadUrl(id, "csv"),
        parquet: api.downloadUrl(id, "parquet"),
        summary: api.downloadUrl(id, "summary"),
        report: api.downloadUrl(id, "report"),
        exports: exportUrls(id),
      });
    });
    // results of a run the form has since moved away from are marked out of date
    let shownScenario: string | null = null;
    const scenarioNow = () => {
      const sc = { ...(this.form.built().scenario as Record<string, unknown>) };
      delete sc.name; // a name is no change of the run
      return JSON.stringify(sc);
    };
    this.store.on(["loaded"], (s) => {
      shownScenario = s.loaded ? scenarioNow() : null;
      results.setStale(false);
    });
    this.store.on(["formRev", "control"], () => {
      if (shownScenario !== null) results.setStale(scenarioNow() !== shownScenario);
    });
    const pair = new PairPanel(this.store, this.form);
    const history = new HistoryTab(this.store, this.form, (run) => {
      void this.store.set({ tab: "compare" }).then(() => pair.choose(run.id));
    });
    const environmentPlots = new EnvironmentPlots(this.store);
    const tabs = new Tabs<TabId>(
      [
        {
          id: "plots",
          key: "tabPlots",
          panel: h("div", {}, environmentPlots.caption, new PlotsPanel(this.store, this.form).el, new ControlPlots(this.store).el, environmentPlots.el),
        },
        { id: "orbit", key: "tabOrbit", panel: new OrbitPanel(this.store).el },
        { id: "compare", key: "tabCompare", panel: h("div", { class: "compare-tab" }, new ComparePanel(this.store, this.form).el, pair.el) },
        { id: "history", key: "tabHistory", panel: history.panel.el },
      ],
      (id) => void this.store.set({ tab: id }),
    );
    this.store.on(["tab"], (s) => tabs.show(s.tab));
    tabs.show("plots");
    onLang((l) => void this.store.set({ lang: l }));
    this.tools = this.toolbar.el;
    const right = h("div", { class: "panel run" }, this.actions.el, results.el, this.viewCard.el);
    this.el = h("main", { class: "layout", id: "main" }, this.form.params.el, h("div", { class: "column" }, this.form.thrusters.el, this.control.el), right, h("section", { class: "panel bottom" }, tabs.el));
  }

  async start(): Promise<boolean> {
    try {
      // the thesis app's defaults: its parameters, every thruster off (thesis sections 5.2-5.3)
      const defaults = { ...(await api.preset("thesis")), firings: [] } as Scenario;
      this.form.setDefaults(defaults);
      this.form.load(defaults, "");
      void this.toolbar.listPresets();
      await this.url.restore();
    } catch {
      this.actions.setStatus("offline");
      return false;
    }
    void this.store.set({ historyRev: 1 });
    // Plotly is large: fetch it while the user fills in the form
    const idle = (window as unknown as { requestIdleCallback?: (f: () => void) => void }).requestIdleCallback ?? ((f: () => void) => setTimeout(f, 200));
    idle(() => void loadPlotly().then(() => this.store.set({ plotlyReady: true })));
    return true;
  }

  skipTarget(): void {
    this.actions.focusSimulate();
  }

  /** for tests and benchmarks */
  probe(): Record<string, unknown> {
    return {
      sceneQuaternion: () => this.viewCard.view.orientation(),
      sceneLabels: () => this.viewCard.view.labels(),
      simTime: () => this.store.get().time,
      timings: () => this.actions.timings.slice(),
      loadedRun: () => this.store.get().loaded?.id ?? null,
      plotlyReady: () => this.store.get().plotlyReady,
      /** the scenario Simulate would send now */
      scenario: () => this.form.built().scenario,
      /** load a scenario into the form, as a file or a link does */
      load: (scenario: Scenario) => this.form.load(scenario),
      lang: () => lang(),
    };
  }
}

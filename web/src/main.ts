// impulso's web app: the thesis's MATLAB app (its chapter 5) in the browser, and more.
// Parameters and thrusters on the left; Simulate, progress, results and the 3D orientation on
// the right; plots, the orbit, the model comparison and the run history below.

import "./style.css";
import { ApiError, InvalidScenario, type RunInfo, type Scenario, type Summary, api, follow } from "./api/client";
import { type Key, apply, lang, onLang, setLang, t } from "./i18n";
import type { Lang } from "./i18n";
import { type Quat, eulerToQuat } from "./model/attitude";
import { type Built, type FormState, type ThrusterForm, controlForField, formFromScenario, scenarioFromForm } from "./model/form";
import { fmtDuration, fmtSimTime } from "./model/format";
import { firingIds } from "./model/layout";
import { type Series, bodyInLvlh, col, differences, maskAt, maxAbs } from "./model/timeseries";
import { compareEmpty, loadPlotly, plotCompare, plotEmpty, plotRun } from "./plots/plots";
import { AttitudeView } from "./scene/attitudeView";
import { LayoutSketch } from "./scene/layoutSketch";
import { OrbitView } from "./scene/orbitView";
import { clear, h } from "./ui/dom";
import { HistoryPanel } from "./ui/history";
import { ParamsPanel } from "./ui/params";
import { ResultsPanel } from "./ui/results";
import { ThrustersPanel } from "./ui/thrusters";

interface Loaded {
  id: string;
  series: Series;
  summary: Summary;
}

interface Timing {
  run: string;
  post_ms: number;
  progress_ms: number;
  fetch_ms: number;
  numbers_ms: number;
  total_ms: number;
}

const PLAY_SECONDS = 6; // a whole run plays in about this long

class App {
  private base: Scenario = {} as Scenario;
  private defaults: Scenario = {} as Scenario;
  private params: ParamsPanel;
  private thrusters: ThrustersPanel;
  private results = new ResultsPanel();
  private history: HistoryPanel;
  private view!: AttitudeView;
  private sketch!: LayoutSketch;
  private orbit: OrbitView | null = null;
  private loaded: Loaded | null = null;
  private time = 0;
  private playing = 0;
  private activeRun: string | null = null;
  private statusKey: { key: Key; args?: Record<string, string | number> } | null = null;
  private validateTimer = 0;
  private plotsDirty = false;
  private compareData: { series: [Series, Series] } | null = null;
  private timings: Timing[] = [];
  private plotlyReady = false;
  /** controls the user has changed: live validation speaks only about those */
  private touched = new Set<string>();
  private presetSelect = h("select", { id: "preset", "data-i18n-label": "preset" }, h("option", { value: "", i18n: "presetDefaults" }));

  // elements
  private simulateBtn = h("button", { type: "button", class: "primary", i18n: "simulate", id: "simulate" });
  private cancelBtn = h("button", { type: "button", class: "secondary", i18n: "cancel", id: "cancel", disabled: true });
  private resetBtn = h("button", { type: "button", class: "secondary", i18n: "reset", id: "reset" });
  private bar = h("div", { class: "bar-fill" });
  private progress = h(
    "div",
    { class: "progress", role: "progressbar", "aria-valuemin": 0, "aria-valuemax": 100, "aria-valuenow": 0, "data-i18n-label": "progress", id: "progress" },
    this.bar,
  );
  private progressText = h("span", { class: "progress-text", id: "progress-text" }, "0%");
  private status = h("p", { class: "status", role: "status", "aria-live": "polite", id: "status" });
  private issues = h("ul", { class: "issues", "aria-live": "polite" });
  private playBtn = h("button", { type: "button", class: "secondary", i18n: "play", id: "play", "aria-pressed": "false", disabled: true });
  private slider = h("input", { type: "range", min: 0, max: 10, step: "any", value: 0, "data-i18n-label": "simTime", id: "sim-time", disabled: true });
  private timeOut = h("output", { id: "sim-time-value", for: "sim-time" }, "0.00 s");
  private viewHost = h("div", { class: "view3d", id: "view3d" });
  private plotHosts = {
    speed: h("div", { class: "plot", id: "plot-speed" }),
    radius: h("div", { class: "plot", id: "plot-radius" }),
    angles: h("div", { class: "plot", id: "plot-angles" }),
    rates: h("div", { class: "plot", id: "plot-rates" }),
    thrusters: h("div", { class: "plot", id: "plot-thrusters" }),
  };
  private compareHosts = {
    angles: h("div", { class: "plot", id: "cmp-angles" }),
    rates: h("div", { class: "plot", id: "cmp-rates" }),
    orbit: h("div", { class: "plot", id: "cmp-orbit" }),
  };
  private compareBtn = h("button", { type: "button", class: "primary", i18n: "compareRun", id: "compare-run" });
  private compareStatus = h("p", { class: "status", role: "status", "aria-live": "polite" });
  private compareMax = h("div", { class: "compare-max" });
  private orbitHost = h("div", { class: "orbit3d", id: "orbit3d" });
  private tabs: { id: string; key: Key; panel: HTMLElement; tab?: HTMLButtonElement }[] = [];
  private activeTab = "plots";

  constructor(private root: HTMLElement) {
    this.params = new ParamsPanel(
      () => this.formChanged(),
      () => this.restoreDefaults(),
    );
    this.thrusters = new ThrustersPanel(() => this.formChanged());
    this.history = new HistoryPanel({
      open: (run) => void this.openRun(run),
      rename: async (run, name) => {
        await api.rename(run.id, name);
        await this.refreshHistory();
      },
      remove: async (run) => {
        if (!window.confirm(t("deleteConfirm", { name: run.name }))) return;
        await api.remove(run.id);
        if (this.loaded?.id === run.id) this.reset();
        await this.refreshHistory();
      },
    });
    this.layout();
    this.root.addEventListener("change", (e) => {
      const id = (e.target as HTMLElement | null)?.id;
      if (id) this.touched.add(id);
    });
    this.view = new AttitudeView(this.viewHost);
    this.sketch = new LayoutSketch(this.thrusters.sketchHost);
    document.documentElement.lang = lang();
    apply(document.body);
    onLang(() => this.relabel());
    this.expose();
  }

  private layout(): void {
    const langSelect = h(
      "select",
      { "aria-label": "Language", id: "language" },
      h("option", { value: "en", lang: "en" }, "English"),
      h("option", { value: "es", lang: "es" }, "Español"),
    );
    langSelect.value = lang();
    langSelect.addEventListener("change", () => setLang(langSelect.value as Lang));
    const fileInput = h("input", { type: "file", accept: ".yaml,.yml,.json,application/yaml,application/json", hidden: true, id: "import-file" });
    fileInput.addEventListener("change", () => {
      const file = fileInput.files?.[0];
      if (file) void this.importFile(file);
      fileInput.value = "";
    });
    const header = h(
      "header",
      { class: "topbar" },
      h("div", { class: "brand" }, h("h1", {}, "impulso"), h("span", { class: "subtitle", i18n: "appSubtitle" })),
      h(
        "div",
        { class: "tools" },
        this.presetSelect,
        h("button", { type: "button", class: "secondary", i18n: "importYaml", onclick: () => fileInput.click() }),
        fileInput,
        h("button", { type: "button", class: "secondary", i18n: "exportYaml", onclick: () => void this.exportYaml() }),
        langSelect,
      ),
    );

    this.simulateBtn.addEventListener("click", () => void this.simulate());
    this.cancelBtn.addEventListener("click", () => void this.cancel());
    this.resetBtn.addEventListener("click", () => this.reset());
    this.playBtn.addEventListener("click", () => this.togglePlay());
    this.slider.addEventListener("input", () => {
      this.stopPlay();
      this.setTime(Number(this.slider.value));
    });

    const actions = h(
      "div",
      { class: "actions" },
      h("div", { class: "buttons" }, this.simulateBtn, this.cancelBtn, this.resetBtn),
      h("div", { class: "progress-row" }, this.progress, this.progressText),
      this.status,
      this.issues,
    );
    const viewCard = h(
      "section",
      { class: "viewcard", "aria-labelledby": "view-title" },
      h("h2", { id: "view-title", i18n: "viewTitle" }),
      this.viewHost,
      h(
        "div",
        { class: "playback" },
        this.playBtn,
        h("label", { class: "slider" }, h("span", { class: "visually-hidden", i18n: "simTime" }), this.slider),
        h("span", { class: "simtime" }, h("span", { i18n: "simTimeShown" }), " ", this.timeOut),
      ),
      h("p", { class: "hint", i18n: "viewHint" }),
    );
    const right = h("div", { class: "panel run" }, actions, this.results.el, viewCard);

    // tabs below
    const exaggerate = h(
      "select",
      { id: "orbit-exaggeration", "aria-labelledby": "orbit-exaggeration-label" },
      ...[1, 100, 1000, 10000, 100000].map((k) => h("option", { value: k }, String(k))),
    );
    exaggerate.addEventListener("change", () => this.orbit?.setExaggeration(Number(exaggerate.value)));
    const plotsPanel = h("div", { class: "plots-grid" }, ...Object.values(this.plotHosts));
    const orbitPanel = h(
      "div",
      { class: "orbit-panel" },
      h("p", { class: "hint", i18n: "orbitHint" }),
      h("label", { class: "inline" }, h("span", { id: "orbit-exaggeration-label", i18n: "orbitExaggerate" }), exaggerate),
      this.orbitHost,
    );
    this.compareBtn.addEventListener("click", () => void this.compare());
    const comparePanel = h(
      "div",
      { class: "compare-panel" },
      h("p", { class: "hint", i18n: "compareIntro" }),
      h("div", { class: "buttons" }, this.compareBtn),
      this.compareStatus,
      this.compareMax,
      h("div", { class: "plots-grid" }, ...Object.values(this.compareHosts)),
    );
    this.tabs = [
      { id: "plots", key: "tabPlots", panel: plotsPanel },
      { id: "orbit", key: "tabOrbit", panel: orbitPanel },
      { id: "compare", key: "tabCompare", panel: comparePanel },
      { id: "history", key: "tabHistory", panel: this.history.el },
    ];
    const tablist = h("div", { class: "tablist", role: "tablist" });
    const panels = h("div", { class: "tabpanels" });
    for (const tab of this.tabs) {
      const btn = h("button", {
        type: "button",
        role: "tab",
        id: `tab-${tab.id}`,
        "aria-controls": `panel-${tab.id}`,
        i18n: tab.key,
        onclick: () => this.showTab(tab.id),
      });
      btn.addEventListener("keydown", (e) => {
        const k = this.tabs.findIndex((x) => x.id === tab.id);
        if (e.key === "ArrowRight" || e.key === "ArrowLeft") {
          const next = this.tabs[(k + (e.key === "ArrowRight" ? 1 : this.tabs.length - 1)) % this.tabs.length];
          this.showTab(next.id);
          next.tab?.focus();
          e.preventDefault();
        }
      });
      tab.tab = btn;
      tablist.append(btn);
      panels.append(h("div", { role: "tabpanel", id: `panel-${tab.id}`, "aria-labelledby": `tab-${tab.id}`, class: "tabpanel" }, tab.panel));
    }
    const bottom = h("section", { class: "panel bottom" }, tablist, panels);

    this.root.append(header, h("main", { class: "layout" }, this.params.el, this.thrusters.el, right, bottom));
    this.showTab("plots");
  }

  private showTab(id: string): void {
    this.activeTab = id;
    for (const tab of this.tabs) {
      const on = tab.id === id;
      tab.tab?.setAttribute("aria-selected", String(on));
      tab.tab?.setAttribute("tabindex", on ? "0" : "-1");
      (document.getElementById(`panel-${tab.id}`) ?? tab.panel.parentElement)!.hidden = !on;
    }
    if (id === "plots" && this.plotsDirty && this.loaded) void this.drawPlots();
    if (id === "orbit") {
      this.orbit ??= new OrbitView(this.orbitHost);
      this.orbit.show(this.loaded?.series ?? null);
    }
    if (id === "history") void this.refreshHistory();
    if (id === "compare" && this.compareData) void this.drawCompare();
  }

  // -- start-up -------------------------------------------------------------------------------

  async start(): Promise<void> {
    try {
      // the thesis app's defaults: its parameters, every thruster off (thesis sections 5.2-5.3)
      this.defaults = { ...(await api.preset("thesis")), firings: [] } as Scenario;
      void this.listPresets();
    } catch {
      this.setStatus("offline");
      return;
    }
    this.base = structuredClone(this.defaults);
    this.loadForm(formFromScenario(this.base));
    void this.refreshHistory();
    // Plotly is large: fetch it while the user fills in the form
    const idle = (window as unknown as { requestIdleCallback?: (f: () => void) => void }).requestIdleCallback ?? ((f: () => void) => setTimeout(f, 200));
    idle(() =>
      void loadPlotly()
        .then(() => (this.loaded ? undefined : plotEmpty(this.plotHosts, this.formDuration())))
        .then(() => (this.plotlyReady = true)),
    );
    document.body.dataset.ready = "true";
  }

  private loadForm(form: FormState): void {
    this.touched.clear();
    this.params.setValues(form.values);
    this.thrusters.set(form.thrusters);
    this.formChanged(false);
  }

  private form(): FormState {
    return { values: this.params.values(), thrusters: this.thrusters.get() };
  }

  private formChanged(validate = true): void {
    const form = this.form();
    const v = form.values;
    this.sketch.update([Number(v.lx), Number(v.ly), Number(v.lz)], this.thrusters.enabledIds());
    if (!this.loaded) {
      this.view.setBox([Number(v.lx), Number(v.ly), Number(v.lz)]);
      this.showInitialAttitude(form);
    }
    if (validate) {
      clearTimeout(this.validateTimer);
      this.validateTimer = window.setTimeout(() => void this.validate(), 250);
    }
  }

  private showInitialAttitude(form: FormState): void {
    const v = form.values;
    const q: Quat = v.reference === "eci" ? [1, 0, 0, 0] : eulerToQuat(Number(v.yaw) || 0, Number(v.pitch) || 0, Number(v.roll) || 0);
    this.view.setOrientation(q);
    this.view.setFiring([]);
  }

  private async listPresets(): Promise<void> {
    for (const p of await api.presets()) this.presetSelect.append(h("option", { value: p.name }, p.title ? `${p.name} · ${p.title}` : p.name));
    this.presetSelect.addEventListener("change", async () => {
      const name = this.presetSelect.value;
      if (!name) return this.restoreDefaults();
      this.base = await api.preset(name);
      this.loadForm(formFromScenario(this.base));
      this.clearIssues();
    });
  }

  private formDuration(): number {
    const d = Number(this.params.values().duration);
    return Number.isFinite(d) && d > 0 ? d : 10;
  }

  private restoreDefaults(): void {
    this.presetSelect.value = "";
    this.base = structuredClone(this.defaults);
    this.loadForm(formFromScenario(this.base));
    this.clearIssues();
  }

  // -- validation messages ----------------------------------------------------------------------

  private async validate(): Promise<void> {
    const built = scenarioFromForm(this.form(), this.base);
    try {
      await api.validate(built.scenario);
      this.clearIssues();
    } catch (err) {
      if (err instanceof InvalidScenario) this.showIssues(err, built, this.touched);
    }
  }

  private clearIssues(): void {
    this.params.clearErrors();
    this.thrusters.clearErrors();
    clear(this.issues);
  }

  private showIssues(err: InvalidScenario, built: Built, only?: Set<string>): void {
    this.clearIssues();
    const orbitKind = this.params.values().orbitKind;
    let first: HTMLElement | null = null;
    for (const issue of err.issues) {
      const ref = controlForField(issue.field, built, orbitKind);
      if (only) {
        const control =
          ref?.kind === "field" ? `f-${ref.id}` : ref?.kind === "pulse" ? `th${ref.thruster}-p${ref.pulse}-${ref.end}` : null;
        if (!control || !only.has(control)) continue;
      }
      if (ref?.kind === "field") {
        this.params.setError(ref.id, issue.msg);
        first ??= document.getElementById(`f-${ref.id}`);
      } else if (ref?.kind === "pulse") {
        this.thrusters.setPulseError(ref.thruster, ref.pulse, ref.end, issue.msg);
        first ??= document.getElementById(`th${ref.thruster}-p${ref.pulse}-${ref.end}`);
      } else if (ref?.kind === "thruster") {
        this.thrusters.setThrusterError(ref.thruster, issue.msg);
      } else {
        this.issues.append(h("li", {}, issue.field ? `${issue.field}: ${issue.msg}` : issue.msg));
      }
    }
    return void first;
  }

  // -- simulate ---------------------------------------------------------------------------------

  private setBusy(busy: boolean): void {
    this.simulateBtn.disabled = busy;
    this.compareBtn.disabled = busy;
    this.cancelBtn.disabled = !busy;
  }

  private setProgress(fraction: number): void {
    const pct = Math.round(Math.max(0, Math.min(1, fraction)) * 100);
    this.progress.setAttribute("aria-valuenow", String(pct));
    this.bar.style.width = `${pct}%`;
    this.progressText.textContent = `${pct}%`;
  }

  private setStatus(key: Key | null, args?: Record<string, string | number>): void {
    this.statusKey = key ? { key, args } : null;
    this.status.textContent = key ? t(key, args) : "";
    this.status.dataset.state = key ?? "";
  }

  async simulate(): Promise<void> {
    const t0 = performance.now();
    this.stopPlay();
    this.clearIssues();
    const built = scenarioFromForm(this.form(), this.base);
    this.setBusy(true);
    this.setProgress(0);
    this.setStatus("statusQueued");
    let id: string;
    try {
      id = (await api.createRun(built.scenario)).id;
    } catch (err) {
      this.setBusy(false);
      this.failed(err, built);
      return;
    }
    const tPost = performance.now();
    this.activeRun = id;
    const handle = follow(id, (e) => {
      this.setProgress(e.progress);
      if (e.status === "running") this.setStatus("statusRunning", { p: Math.round(e.progress * 100) });
    });
    let final;
    try {
      final = await handle.done;
    } catch (err) {
      this.setBusy(false);
      this.failed(err, built);
      return;
    }
    const tDone = performance.now();
    this.activeRun = null;
    if (final.status === "done") {
      this.setProgress(1);
      try {
        const timing = await this.loadResults(id, t0);
        this.timings.push({ ...timing, post_ms: tPost - t0, progress_ms: tDone - tPost });
        this.setStatus("statusDone", { t: fmtDuration((performance.now() - t0) / 1000) });
      } catch (err) {
        this.failed(err, built);
      }
    } else if (final.status === "cancelled") {
      this.setStatus("statusCancelled");
    } else {
      this.setStatus("statusFailed", { e: final.error ?? "?" });
    }
    this.setBusy(false);
    void this.refreshHistory();
  }

  private failed(err: unknown, built: Built): void {
    if (err instanceof InvalidScenario) {
      this.showIssues(err, built);
      this.setStatus("statusInvalid");
    } else if (err instanceof ApiError) {
      this.setStatus("statusFailed", { e: err.message });
    } else {
      this.setStatus("unknownError", { e: String(err) });
    }
  }

  private async cancel(): Promise<void> {
    const id = this.activeRun;
    if (!id) return;
    this.cancelBtn.disabled = true;
    try {
      await api.cancel(id);
    } catch {
      /* it finished meanwhile */
    }
  }

  /** fetch a finished run's results and show them; returns the times it took */
  private async loadResults(id: string, t0: number): Promise<Omit<Timing, "post_ms" | "progress_ms">> {
    const tf = performance.now();
    const [summary, series] = await Promise.all([api.summary(id), api.timeseries(id)]);
    const tFetched = performance.now();
    this.loaded = { id, series, summary };
    this.compareData = null;
    const a0 = col(series, "a_m")[0];
    this.results.show(summary, a0, { csv: api.downloadUrl(id, "csv"), parquet: api.downloadUrl(id, "parquet"), summary: api.downloadUrl(id, "summary"), report: api.downloadUrl(id, "report") }, (k) => t(k));
    const size = (summary.scenario?.spacecraft?.size_m ?? [0.1, 0.1, 0.1]) as [number, number, number];
    this.view.setBox(size);
    const times = col(series, "t_s");
    const end = times[times.length - 1];
    this.slider.max = String(end);
    this.slider.step = String(times.length > 1 ? (times[1] - times[0]) / 2 : "any");
    this.slider.disabled = false;
    this.playBtn.disabled = false;
    this.setTime(end);
    this.view.renderNow();
    const tNumbers = performance.now();
    if (this.activeTab === "plots") await this.drawPlots();
    else this.plotsDirty = true;
    if (this.activeTab === "orbit") this.orbit?.show(series);
    await new Promise((r) => requestAnimationFrame(() => r(null)));
    const tEnd = performance.now();
    document.body.dataset.results = id;
    return { run: id, fetch_ms: tFetched - tf, numbers_ms: tNumbers - tFetched, total_ms: tEnd - t0 };
  }

  private async drawPlots(): Promise<void> {
    if (!this.loaded) return;
    this.plotsDirty = false;
    await plotRun(this.plotHosts, this.loaded.series);
  }

  // -- playback -----------------------------------------------------------------------------------

  private setTime(time: number): void {
    if (!this.loaded) return;
    const s = this.loaded.series;
    this.time = time;
    this.slider.value = String(time);
    this.timeOut.textContent = fmtSimTime(time, Number(this.slider.max));
    this.view.setOrientation(bodyInLvlh(s, time));
    const firing = firingIds(maskAt(s, time));
    this.view.setFiring(firing);
    this.thrusters.showFiring(firing);
  }

  private togglePlay(): void {
    if (this.playing) {
      this.stopPlay();
      return;
    }
    if (!this.loaded) return;
    const end = Number(this.slider.max);
    if (this.time >= end - 1e-9) this.setTime(0);
    const rate = end / PLAY_SECONDS;
    let last = performance.now();
    this.playBtn.setAttribute("aria-pressed", "true");
    this.playBtn.classList.add("playing");
    const step = (now: number) => {
      const next = Math.min(end, this.time + ((now - last) / 1000) * rate);
      last = now;
      this.setTime(next);
      if (next >= end) this.stopPlay();
      else this.playing = requestAnimationFrame(step);
    };
    this.playing = requestAnimationFrame(step);
  }

  private stopPlay(): void {
    if (this.playing) cancelAnimationFrame(this.playing);
    this.playing = 0;
    this.playBtn.setAttribute("aria-pressed", "false");
    this.playBtn.classList.remove("playing");
  }

  // -- reset ----------------------------------------------------------------------------------------

  reset(): void {
    this.stopPlay();
    this.loaded = null;
    this.compareData = null;
    this.results.clear();
    if (this.plotlyReady) {
      void plotEmpty(this.plotHosts, this.formDuration());
      void compareEmpty(this.compareHosts);
    }
    clear(this.compareMax);
    this.compareStatus.textContent = "";
    this.orbit?.show(null);
    this.slider.value = "0";
    this.slider.disabled = true;
    this.playBtn.disabled = true;
    this.timeOut.textContent = fmtSimTime(0, 10);
    this.setProgress(0);
    this.setStatus(null);
    this.thrusters.showFiring([]);
    delete document.body.dataset.results;
    this.formChanged(false);
  }

  // -- compare models ---------------------------------------------------------------------------

  private async compare(): Promise<void> {
    this.clearIssues();
    const built = scenarioFromForm(this.form(), this.base);
    this.setBusy(true);
    this.compareStatus.textContent = t("statusCompare", { p: 0 });
    try {
      const ids = await api.compare(built.scenario);
      const progress = { a: 0, b: 0 };
      const show = () => (this.compareStatus.textContent = t("statusCompare", { p: Math.round(((progress.a + progress.b) / 2) * 100) }));
      const [a, b] = await Promise.all([
        follow(ids.nonlinear, (e) => ((progress.a = e.progress), show())).done,
        follow(ids.thesis_linear, (e) => ((progress.b = e.progress), show())).done,
      ]);
      if (a.status !== "done" || b.status !== "done") {
        this.compareStatus.textContent = t("statusFailed", { e: a.error ?? b.error ?? a.status });
        return;
      }
      const [sa, sb] = await Promise.all([api.timeseries(ids.nonlinear), api.timeseries(ids.thesis_linear)]);
      this.compareData = { series: [sa, sb] };
      this.compareStatus.textContent = "";
      await this.drawCompare();
    } catch (err) {
      if (err instanceof InvalidScenario) {
        this.showIssues(err, built);
        this.compareStatus.textContent = t("statusInvalid");
      } else this.compareStatus.textContent = t("unknownError", { e: String(err) });
    } finally {
      this.setBusy(false);
      void this.refreshHistory();
    }
  }

  private async drawCompare(): Promise<void> {
    if (!this.compareData) return;
    const d = differences(...this.compareData.series);
    clear(this.compareMax);
    const rows: [string, number[], string][] = [
      ["Δroll", d.roll_deg, "°"],
      ["Δpitch", d.pitch_deg, "°"],
      ["Δyaw", d.yaw_deg, "°"],
      ["Δr", d.radius_m, " m"],
      ["Δ|v|", d.speed_m_s, " m/s"],
    ];
    this.compareMax.append(
      h("span", { i18n: "compareMax" }, t("compareMax")),
      ...rows.map(([name, values, unit]) => h("span", { class: "chip", "data-diff": name }, `${name} ${maxAbs(values).toPrecision(3)}${unit}`)),
    );
    await plotCompare(this.compareHosts, d);
  }

  // -- history ----------------------------------------------------------------------------------

  private async refreshHistory(): Promise<void> {
    try {
      this.history.set(await api.runs());
    } catch {
      /* the server is away; the list stays as it was */
    }
  }

  private async openRun(run: RunInfo): Promise<void> {
    const detail = await api.run(run.id);
    this.base = detail.scenario as Scenario;
    this.loadForm(formFromScenario(this.base));
    this.clearIssues();
    this.setProgress(1);
    await this.loadResults(run.id, performance.now());
    this.setStatus(null);
    this.showTab("plots");
    window.scrollTo({ top: 0, behavior: "smooth" });
  }

  // -- YAML ---------------------------------------------------------------------------------------

  private async importFile(file: File): Promise<void> {
    try {
      const scenario = await api.importYaml(await file.text());
      this.base = scenario;
      this.loadForm(formFromScenario(scenario));
      this.clearIssues();
      this.setStatus(null);
    } catch (err) {
      this.clearIssues();
      this.setStatus("importFailed");
      if (err instanceof InvalidScenario) {
        for (const i of err.issues) this.issues.append(h("li", {}, i.field ? `${i.field}: ${i.msg}` : i.msg));
      }
    }
  }

  private async exportYaml(): Promise<void> {
    const built = scenarioFromForm(this.form(), this.base);
    try {
      const text = await api.exportYaml(built.scenario);
      const name = String((built.scenario as { name?: string }).name || "scenario").replace(/[^\w.-]+/g, "-");
      const url = URL.createObjectURL(new Blob([text], { type: "application/yaml" }));
      const a = h("a", { href: url, download: `${name}.yaml` });
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 1000);
    } catch (err) {
      this.failed(err, built);
    }
  }

  // -- language -----------------------------------------------------------------------------------

  private relabel(): void {
    (document.getElementById("language") as HTMLSelectElement).value = lang();
    if (this.statusKey) this.status.textContent = t(this.statusKey.key, this.statusKey.args);
    this.history.render();
    if (this.loaded && this.activeTab === "plots") void this.drawPlots();
    else if (this.loaded) this.plotsDirty = true;
    else if (this.plotlyReady) void plotEmpty(this.plotHosts, this.formDuration());
    if (this.compareData) void this.drawCompare();
    this.thrusters.set(this.thrusters.get() as ThrusterForm[]);
  }

  // -- for tests and benchmarks -----------------------------------------------------------------

  private expose(): void {
    window.__impulso = {
      sceneQuaternion: () => this.view.orientation(),
      simTime: () => this.time,
      timings: () => this.timings.slice(),
      loadedRun: () => this.loaded?.id ?? null,
      plotlyReady: () => this.plotlyReady,
      lang: () => lang(),
    };
  }
}

const app = new App(document.getElementById("app")!);
void app.start();

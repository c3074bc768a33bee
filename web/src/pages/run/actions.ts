// Simulate, Cancel and Reset, the progress bar and the status line.

import { ApiError, InvalidScenario, api, follow } from "../../api/client";
import { type Key, lang, t } from "../../i18n";
import type { Built } from "../../model/form";
import { fmtDuration, localeOf } from "../../model/format";
import { h } from "../../ui/dom";
import type { RunForm } from "./form";
import { loadRun, type Timing } from "./runs";
import type { RunStore } from "./state";

export class ActionsPanel {
  readonly el: HTMLElement;
  readonly timings: Timing[] = [];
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
  private statusKey: { key: Key; args?: Record<string, string | number> } | null = null;
  /** the last run's time (s), formatted in the language of the moment */
  private took = 0;
  private activeRun: string | null = null;

  constructor(
    private store: RunStore,
    private form: RunForm,
  ) {
    this.simulateBtn.addEventListener("click", () => void this.simulate());
    this.cancelBtn.addEventListener("click", () => void this.cancel());
    this.resetBtn.addEventListener("click", () => this.reset());
    this.el = h(
      "div",
      { class: "actions" },
      h("div", { class: "buttons" }, this.simulateBtn, this.cancelBtn, this.resetBtn),
      h("div", { class: "progress-row" }, this.progress, this.progressText),
      this.status,
      form.issues,
    );
    store.on(["busy"], (s) => {
      // aria-disabled, not disabled: a disabled button loses the focus (Enter on Simulate would
      // leave the keyboard on the page's body); a click while busy does nothing
      this.simulateBtn.setAttribute("aria-disabled", String(s.busy));
      this.cancelBtn.disabled = !s.busy || !this.activeRun;
    });
    store.on(["lang"], () => {
      if (this.statusKey) this.status.textContent = this.statusText(this.statusKey.key, this.statusKey.args);
    });
    store.on(["loaded"], (s) => {
      if (s.loaded) this.setProgress(1);
    });
  }

  focusSimulate(): void {
    this.simulateBtn.focus();
  }

  private setProgress(fraction: number): void {
    const pct = Math.round(Math.max(0, Math.min(1, fraction)) * 100);
    this.progress.setAttribute("aria-valuenow", String(pct));
    this.bar.style.width = `${pct}%`;
    this.progressText.textContent = `${pct}%`;
  }

  setStatus(key: Key | null, args?: Record<string, string | number>): void {
    this.statusKey = key ? { key, args } : null;
    this.status.textContent = key ? this.statusText(key, args) : "";
    this.status.dataset.state = key ?? "";
  }

  private statusText(key: Key, args?: Record<string, string | number>): string {
    return t(key, key === "statusDone" ? { t: fmtDuration(this.took, localeOf(lang())) } : args);
  }

  async simulate(): Promise<void> {
    if (this.store.get().busy) return;
    const t0 = performance.now();
    this.form.clearIssues();
    const built = this.form.built(true);
    void this.store.set({ busy: true });
    let check;
    try {
      check = await this.form.checkForRun(built);
    } catch (err) {
      void this.store.set({ busy: false });
      this.failed(err, built);
      return;
    }
    if (!check.ok) {
      void this.store.set({ busy: false });
      this.setStatus(check.atFields ? "statusInvalid" : "statusRefused");
      return;
    }
    this.setProgress(0);
    this.setStatus("statusQueued");
    let id: string;
    try {
      id = (await api.createRun(built.scenario)).id;
    } catch (err) {
      void this.store.set({ busy: false });
      this.failed(err, built);
      return;
    }
    const tPost = performance.now();
    this.activeRun = id;
    this.cancelBtn.disabled = false;
    let final;
    try {
      final = await follow(id, (e) => {
        this.setProgress(e.progress);
        if (e.status === "running") this.setStatus("statusRunning", { p: Math.round(e.progress * 100) });
      }).done;
    } catch (err) {
      this.activeRun = null;
      void this.store.set({ busy: false });
      this.failed(err, built);
      return;
    }
    const tDone = performance.now();
    this.activeRun = null;
    if (final.status === "done") {
      this.setProgress(1);
      try {
        const timing = await loadRun(this.store, id, t0);
        this.timings.push({ ...timing, post_ms: tPost - t0, progress_ms: tDone - tPost });
        this.took = (performance.now() - t0) / 1000;
        this.setStatus("statusDone");
      } catch (err) {
        this.failed(err, built);
      }
    } else if (final.status === "cancelled") {
      this.setStatus("statusCancelled");
    } else {
      this.setStatus("statusFailed", { e: final.error ?? "?" });
    }
    void this.store.set({ busy: false, historyRev: this.store.get().historyRev + 1 });
  }

  failed(err: unknown, built: Built): void {
    if (err instanceof InvalidScenario) {
      this.setStatus(this.form.showIssues(err, built) ? "statusInvalid" : "statusRefused");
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

  reset(): void {
    delete document.body.dataset.results;
    this.setProgress(0);
    this.setStatus(null);
    void this.store.set({ loaded: null, time: 0, firing: [] });
    void this.store.set({ formRev: this.store.get().formRev + 1 });
  }
}

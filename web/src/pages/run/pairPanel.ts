// Compare two runs: pick two of the server's runs (or a run and the current form, which is run
// first), see their parameter differences, both on every plot, and B − A on the difference
// plots of "Compare models".

import { type RunInfo, type Scenario, api, follow } from "../../api/client";
import { t } from "../../i18n";
import { scenarioDiff } from "../../model/scenarioDiff";
import { type Series, col, differences, numericalFloor } from "../../model/timeseries";
import { eclipseBands } from "../../model/eclipse";
import { plotCompare, plotOverlay } from "../../plots/plots";
import { clear, h } from "../../ui/dom";
import { plotFrame, runPlotFrames, runPlotHosts } from "../../ui/plotFrame";
import type { RunForm } from "./form";
import type { RunStore } from "./state";

const FORM = "__form__"; // the choice "the current form": run it, then compare

export class PairPanel {
  readonly el: HTMLElement;
  private pickA = h("select", { id: "pair-a", "data-i18n-label": "pairA" });
  private pickB = h("select", { id: "pair-b", "data-i18n-label": "pairB" });
  private btn = h("button", { type: "button", class: "primary", i18n: "pairRun", id: "pair-run" });
  private status = h("p", { class: "status", role: "status", "aria-live": "polite", id: "pair-status" });
  private diffList = h("ul", { class: "pair-diff", id: "pair-diff" });
  private overlay = runPlotHosts("pair");
  private diffs = {
    angles: h("div", { class: "plot", id: "pair-d-angles" }),
    rates: h("div", { class: "plot", id: "pair-d-rates" }),
    orbit: h("div", { class: "plot", id: "pair-d-orbit" }),
  };
  private runs: RunInfo[] = [];
  private shown: { a: Series; b: Series; names: [string, string] } | null = null;

  constructor(
    private store: RunStore,
    private form: RunForm,
  ) {
    this.btn.addEventListener("click", () => void this.compare());
    const d = this.diffs;
    this.el = h(
      "section",
      { class: "pair-panel", "aria-labelledby": "pair-title" },
      h("h3", { id: "pair-title", i18n: "pairTitle" }),
      h("p", { class: "hint", i18n: "pairIntro" }),
      h(
        "div",
        { class: "pair-pick" },
        h("label", { class: "inline" }, h("span", { i18n: "pairA" }), this.pickA),
        h("label", { class: "inline" }, h("span", { i18n: "pairB" }), this.pickB),
        this.btn,
      ),
      this.status,
      this.diffList,
      h(
        "div",
        { class: "plots-grid", id: "pair-plots", hidden: true },
        ...runPlotFrames(this.overlay),
        plotFrame(d.angles, "pairAngles"),
        plotFrame(d.rates, "pairRates"),
        plotFrame(d.orbit, "pairOrbit"),
      ),
    );
    store.on(["busy"], (s) => void (this.btn.disabled = s.busy));
    store.on(["tab", "historyRev"], (s) => (s.tab === "compare" ? this.refresh() : undefined));
    store.on(["lang"], () => {
      this.fill();
      if (this.shown && this.store.get().tab === "compare") void this.draw();
    });
  }

  /** pick `id` as A (History's "Compare"); B stays, or becomes another run */
  choose(id: string): void {
    this.pickA.value = id;
    if (this.pickB.value === id) this.pickB.value = this.runs.find((r) => r.id !== id)?.id ?? FORM;
  }

  private async refresh(): Promise<void> {
    try {
      this.runs = (await api.runs()).filter((r) => r.status === "done");
    } catch {
      return;
    }
    this.fill();
  }

  private fill(): void {
    for (const [select, fallback] of [
      [this.pickA, this.runs[1]?.id ?? this.runs[0]?.id ?? FORM],
      [this.pickB, this.runs[0]?.id ?? FORM],
    ] as const) {
      const keep = select.value;
      clear(select);
      for (const r of this.runs) select.append(h("option", { value: r.id }, r.name));
      select.append(h("option", { value: FORM }, t("pairForm")));
      select.value = [...select.options].some((o) => o.value === keep) ? keep : fallback;
    }
  }

  /** the run id a choice stands for; the current form is run first */
  private async resolve(choice: string): Promise<string | null> {
    if (choice !== FORM) return choice;
    const built = this.form.built(true);
    if (!(await this.form.checkForRun(built)).ok) return null;
    const id = (await api.createRun(built.scenario)).id;
    const final = await follow(id, (e) => (this.status.textContent = t("statusRunning", { p: Math.round(e.progress * 100) }))).done;
    return final.status === "done" ? id : null;
  }

  private async compare(): Promise<void> {
    void this.store.set({ busy: true });
    this.status.textContent = "";
    try {
      const a = await this.resolve(this.pickA.value);
      const b = await this.resolve(this.pickB.value);
      if (!a || !b) {
        this.status.textContent = t("statusInvalid");
        return;
      }
      const [da, db, sa, sb] = await Promise.all([api.run(a), api.run(b), api.timeseries(a), api.timeseries(b)]);
      clear(this.diffList);
      const diff = scenarioDiff(da.scenario, db.scenario);
      if (!diff.length) this.diffList.append(h("li", { i18n: "pairSame" }));
      for (const f of diff) this.diffList.append(h("li", { "data-path": f.path }, h("code", {}, f.path), `: ${f.a} → ${f.b}`));
      this.shown = { a: sa, b: sb, names: [`A`, `B`] };
      this.status.textContent = t("pairShown", { a: (da.scenario as Scenario).name ?? a, b: (db.scenario as Scenario).name ?? b });
      await this.draw();
    } catch (err) {
      this.status.textContent = t("unknownError", { e: String(err) });
    } finally {
      void this.store.set({ busy: false, historyRev: this.store.get().historyRev + 1 });
    }
  }

  private async draw(): Promise<void> {
    if (!this.shown) return;
    const { a, b, names } = this.shown;
    (this.el.querySelector("#pair-plots") as HTMLElement).hidden = false;
    await plotOverlay(this.overlay, a, b, names);
    const floors = { radius_m: numericalFloor(col(a, "radius_m")), speed_m_s: numericalFloor(col(a, "speed_m_s")) };
    await plotCompare(this.diffs, differences(a, b), floors, ["pairAngles", "pairRates", "pairOrbit"], eclipseBands(a));
  }
}

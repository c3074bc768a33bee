// The Compare models tab: the form run with the coupled model and with the thesis's linear one,
// their largest differences and the difference plots.

import { InvalidScenario, api, follow } from "../../api/client";
import { t } from "../../i18n";
import { type Series, col, differences, maxAbs, numericalFloor } from "../../model/timeseries";
import { eclipseBands } from "../../model/eclipse";
import { plotCompare } from "../../plots/plots";
import { clear, h } from "../../ui/dom";
import { plotFrame } from "../../ui/plotFrame";
import type { RunForm } from "./form";
import type { RunStore } from "./state";

export class ComparePanel {
  readonly el: HTMLElement;
  private btn = h("button", { type: "button", class: "primary", i18n: "compareRun", id: "compare-run" });
  private status = h("p", { class: "status", role: "status", "aria-live": "polite" });
  private max = h("div", { class: "compare-max" });
  private hosts = {
    angles: h("div", { class: "plot", id: "cmp-angles" }),
    rates: h("div", { class: "plot", id: "cmp-rates" }),
    orbit: h("div", { class: "plot", id: "cmp-orbit" }),
  };
  private data: [Series, Series] | null = null;
  /** hidden until there is a comparison: empty frames say nothing */
  private grid = h("div", { class: "plots-grid", hidden: true });

  constructor(
    private store: RunStore,
    private form: RunForm,
  ) {
    this.btn.addEventListener("click", () => void this.compare());
    this.el = h(
      "div",
      { class: "compare-panel" },
      h("p", { class: "hint", i18n: "compareIntro" }),
      h("div", { class: "buttons" }, this.btn),
      this.status,
      this.max,
      this.grid,
    );
    this.grid.append(plotFrame(this.hosts.angles, "compareAngles"), plotFrame(this.hosts.rates, "compareRates"), plotFrame(this.hosts.orbit, "compareOrbit"));
    store.on(["busy"], (s) => void (this.btn.disabled = s.busy));
    store.on(["tab", "lang"], (s) => (s.tab === "compare" && this.data ? this.draw() : undefined));
    store.on(["loaded"], (s) => {
      if (s.loaded) return;
      // Reset empties the comparison too
      this.data = null;
      this.grid.hidden = true;
      clear(this.max);
      this.status.textContent = "";
    });
  }

  private async compare(): Promise<void> {
    this.form.clearIssues();
    const built = this.form.built(true);
    const check = await this.form.checkForRun(built);
    if (!check.ok) {
      this.status.textContent = t(check.atFields ? "statusInvalid" : "statusRefused");
      return;
    }
    void this.store.set({ busy: true });
    this.status.textContent = t("statusCompare", { p: 0 });
    try {
      const ids = await api.compare(built.scenario);
      const progress = { a: 0, b: 0 };
      const show = () => (this.status.textContent = t("statusCompare", { p: Math.round(((progress.a + progress.b) / 2) * 100) }));
      const [a, b] = await Promise.all([
        follow(ids.nonlinear, (e) => ((progress.a = e.progress), show())).done,
        follow(ids.thesis_linear, (e) => ((progress.b = e.progress), show())).done,
      ]);
      if (a.status !== "done" || b.status !== "done") {
        this.status.textContent = t("statusFailed", { e: a.error ?? b.error ?? a.status });
        return;
      }
      const [sa, sb] = await Promise.all([api.timeseries(ids.nonlinear), api.timeseries(ids.thesis_linear)]);
      this.data = [sa, sb];
      this.status.textContent = "";
      await this.draw();
    } catch (err) {
      if (err instanceof InvalidScenario) {
        this.form.showIssues(err, built);
        this.status.textContent = t("statusInvalid");
      } else this.status.textContent = t("unknownError", { e: String(err) });
    } finally {
      void this.store.set({ busy: false, historyRev: this.store.get().historyRev + 1 });
    }
  }

  private async draw(): Promise<void> {
    if (!this.data) return;
    this.grid.hidden = false;
    const d = differences(...this.data);
    const floors = { radius_m: numericalFloor(col(this.data[0], "radius_m")), speed_m_s: numericalFloor(col(this.data[0], "speed_m_s")) };
    clear(this.max);
    const rows: [string, number[], string, number][] = [
      // the rotation from one attitude to the other: the difference that does not depend on how the angles are written
      ...(d.attitude_deg ? [["Δattitude", d.attitude_deg, "°", 0] as [string, number[], string, number]] : []),
      ["Δroll", d.roll_deg, "°", 0],
      ["Δpitch", d.pitch_deg, "°", 0],
      ["Δyaw", d.yaw_deg, "°", 0],
      ["Δr", d.radius_m, " m", floors.radius_m],
      ["Δ|v|", d.speed_m_s, " m/s", floors.speed_m_s],
    ];
    this.max.append(
      h("span", { i18n: "compareMax" }, t("compareMax")),
      ...rows.map(([name, values, unit, floor]) => {
        const m = maxAbs(values);
        // round-off is not a finding: say so instead of printing 1e-9 m as if it meant something
        const below = floor > 0 && m < floor;
        return h(
          "span",
          { class: below ? "chip floor" : "chip", "data-diff": name, "data-below-floor": below ? "true" : undefined },
          below ? t("belowFloor", { name, floor: `${floor.toExponential(0)}${unit}` }) : `${name === "Δattitude" ? t("compareAttitude") : name} ${m.toPrecision(3)}${unit}`,
        );
      }),
    );
    await plotCompare(this.hosts, d, floors, undefined, eclipseBands(this.data[0]));
  }
}

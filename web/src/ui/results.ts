// The results: the final orbit and attitude from the propagated state, with the analytic
// post-impulse estimate (docs/models.md) beside them, and the downloads.

import { type Key, lang, t } from "../i18n";
import type { Summary } from "../api/client";
import { EXPORT_FORMATS, EXPORT_LABELS, type ExportFormat } from "../api/exports";
import { fmt as fmtEn, fmtCount, fmtSci as fmtSciEn, localeOf } from "../model/format";
import { clear, h } from "./dom";

interface Row {
  key: string;
  label: Key;
  sim: (s: Summary, a0: number) => string;
  analytic?: (s: Summary, a0: number) => string;
  /** Shown only when this holds (e.g. mean elements exist only with zonal harmonics). */
  when?: (s: Summary) => boolean;
}

const locale = () => localeOf(lang());
const fmt = (x: number | null | undefined, d = 3) => fmtEn(x, d, locale());
const fmtSci = (x: number | null | undefined, d = 4) => fmtSciEn(x, d, locale());
const km = (m: number | null | undefined, d = 4) => fmt(m === null || m === undefined ? m : m / 1000, d);

const ROWS: Row[] = [
  { key: "speed", label: "rSpeed", sim: (s) => fmt(s.final?.speed_m_s, 4), analytic: (s) => fmt(s.analytic?.vf_m_s, 4) },
  { key: "a", label: "rA", sim: (s) => km(s.final?.a_m, 4), analytic: (s) => km(s.analytic?.a_m, 4) },
  {
    key: "da",
    label: "rDa",
    sim: (s, a0) => fmt(s.final?.a_m - a0, 3),
    analytic: (s) => fmt(s.analytic?.delta_a_m, 3),
  },
  // With J2 the osculating a swings by kilometres twice a revolution: the mean change is the
  // one to set beside the impulse estimate (docs/models.md, "Mean elements").
  {
    key: "da-mean",
    label: "rDaMean",
    sim: (s) => fmt(s.mean?.delta_a_m, 3),
    analytic: (s) => fmt(s.analytic?.delta_a_m, 3),
    when: (s) => Boolean(s.mean),
  },
  { key: "apogee", label: "rApogee", sim: (s) => km(s.final?.apogee_altitude_m, 4), analytic: (s) => km(s.analytic?.apogee_altitude_m, 4) },
  { key: "perigee", label: "rPerigee", sim: (s) => km(s.final?.perigee_altitude_m, 4), analytic: (s) => km(s.analytic?.perigee_altitude_m, 4) },
  { key: "e", label: "rE", sim: (s) => fmtSci(s.final?.e, 3), analytic: (s) => fmtSci(s.analytic?.e, 3) },
  { key: "period", label: "rPeriod", sim: (s) => fmt(s.final?.period_s, 3), analytic: (s) => fmt(s.analytic?.period_s, 3) },
  { key: "i", label: "rI", sim: (s) => fmt(s.final?.i_deg, 4) },
  { key: "dv", label: "rDv", sim: (s) => fmt(s.delta_v_m_s, 5), analytic: (s) => fmt(s.analytic?.dv_m_s, 5) },
  { key: "prop", label: "rProp", sim: (s) => fmtSci(s.propellant_kg ?? 0, 3) },
  { key: "roll", label: "rRoll", sim: (s) => fmt(s.final?.roll_deg, 3) },
  { key: "pitch", label: "rPitch", sim: (s) => fmt(s.final?.pitch_deg, 3) },
  { key: "yaw", label: "rYaw", sim: (s) => fmt(s.final?.yaw_deg, 3) },
];

export class ResultsPanel {
  readonly el: HTMLElement;
  private body: HTMLElement;
  private downloads: HTMLElement;
  private solver: HTMLElement;

  constructor() {
    this.body = h("div", { class: "results-body" });
    this.downloads = h("div", { class: "downloads", hidden: true });
    this.solver = h("p", { class: "hint solver" });
    this.el = h(
      "section",
      { class: "results", "aria-labelledby": "results-title" },
      h("h2", { id: "results-title", i18n: "resultsTitle" }),
      this.body,
      this.solver,
      this.downloads,
    );
    this.clear();
  }

  clear(): void {
    clear(this.body);
    this.body.append(h("p", { class: "empty", i18n: "resultsEmpty" }));
    this.downloads.hidden = true;
    this.solver.textContent = "";
    this.el.dataset.state = "empty";
  }

  show(
    summary: Summary,
    a0: number,
    urls: { csv: string; parquet: string; summary: string; report: string; exports?: Record<ExportFormat, string> },
  ): void {
    const tr = (k: Key) => t(k);
    clear(this.body);
    const table = h(
      "table",
      { class: "results-table", "aria-labelledby": "results-title" },
      h("thead", {}, h("tr", {}, h("th", { scope: "col", i18n: "quantity" }, tr("quantity")), h("th", { scope: "col", i18n: "simulated" }, tr("simulated")), h("th", { scope: "col", i18n: "analytic" }, tr("analytic")))),
    );
    const tbody = h("tbody");
    for (const row of ROWS) {
      if (row.when && !row.when(summary)) continue;
      tbody.append(
        h(
          "tr",
          { "data-result": row.key },
          h("th", { scope: "row", i18n: row.label }, tr(row.label)),
          h("td", { class: "sim", "data-value": row.key }, row.sim(summary, a0)),
          h("td", { class: "analytic" }, row.analytic ? row.analytic(summary, a0) : ""),
        ),
      );
    }
    table.append(tbody);
    this.body.append(table);
    if (summary.analytic?.escape) this.body.append(h("p", { class: "hint", i18n: "escape" }, tr("escape")));
    const sv = summary.solver ?? {};
    this.solver.textContent = t("solverLine", {
      method: sv.method ?? "",
      steps: fmtCount(sv.steps, locale()),
      evals: fmtCount(sv.evaluations, locale()),
      ms: sv.wall_time_s !== undefined && sv.wall_time_s !== null ? fmt(sv.wall_time_s * 1000, 1) : "?",
    });
    clear(this.downloads);
    this.downloads.append(
      h("span", { i18n: "downloads" }, tr("downloads")),
      h("a", { href: urls.csv, download: "", i18n: "dlCsv", class: "button secondary" }, tr("dlCsv")),
      h("a", { href: urls.parquet, download: "", i18n: "dlParquet", class: "button secondary" }, tr("dlParquet")),
      h("a", { href: urls.summary, download: "", i18n: "dlSummary", class: "button secondary" }, tr("dlSummary")),
      h("a", { href: urls.report, download: "", i18n: "dlReport", class: "button secondary" }, tr("dlReport")),
      // CCSDS OEM and AEM and CZML (docs/exports.md)
      ...EXPORT_FORMATS.flatMap((f) => {
        const href = urls.exports?.[f];
        return href ? [h("a", { href, download: "", i18n: EXPORT_LABELS[f], class: "button secondary" }, tr(EXPORT_LABELS[f]))] : [];
      }),
    );
    this.downloads.hidden = false;
    this.el.dataset.state = "shown";
  }
}

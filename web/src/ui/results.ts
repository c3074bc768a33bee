// The results: the final orbit and attitude from the propagated state, with the analytic
// post-impulse estimate (docs/models.md) beside them, and the downloads.

import { type Key, lang, t } from "../i18n";
import type { Summary } from "../api/client";
import { EXPORT_FORMATS, EXPORT_LABELS, type ExportFormat } from "../api/exports";
import { fmt as fmtEn, fmtCount, localeOf } from "../model/format";
import { RESULT_ROWS } from "../model/resultRows";
import { ruleText } from "../i18n/ruleMessages";
import { clear, h } from "./dom";

const locale = () => localeOf(lang());
const fmt = (x: number | null | undefined, d = 3) => fmtEn(x, d, locale());

export class ResultsPanel {
  readonly el: HTMLElement;
  private body: HTMLElement;
  private downloads: HTMLElement;
  private solver: HTMLElement;
  private stale: HTMLElement;

  constructor() {
    this.body = h("div", { class: "results-body" });
    this.downloads = h("div", { class: "downloads", hidden: true });
    this.solver = h("p", { class: "hint solver" });
    this.stale = h("p", { class: "stale-note", role: "status", id: "results-stale", i18n: "resultsStale", hidden: true });
    this.el = h(
      "section",
      { class: "results", "aria-labelledby": "results-title" },
      h("h2", { id: "results-title", i18n: "resultsTitle" }),
      this.stale,
      this.body,
      this.solver,
      this.downloads,
    );
    this.clear();
  }

  /** mark the results as those of the form before its last changes (or not) */
  setStale(stale: boolean): void {
    this.stale.hidden = !stale;
    if (stale) this.el.dataset.stale = "true";
    else delete this.el.dataset.stale;
  }

  clear(): void {
    this.setStale(false);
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
    for (const row of RESULT_ROWS) {
      if (row.when && !row.when(summary)) continue;
      tbody.append(
        h(
          "tr",
          { "data-result": row.key },
          h("th", { scope: "row", i18n: row.label }, tr(row.label)),
          h("td", { class: "sim", "data-value": row.key }, row.sim(summary, a0, locale())),
          h("td", { class: "analytic" }, row.analytic ? row.analytic(summary, a0, locale()) : ""),
        ),
      );
    }
    table.append(tbody);
    this.body.append(table);
    if (summary.analytic?.escape) this.body.append(h("p", { class: "hint", i18n: "escape" }, tr("escape")));
    // what the run itself found (summary.json's `warnings`: an rk4 step that turned the body fast)
    const found = Array.isArray(summary.warnings) ? (summary.warnings as { field?: string; msg?: string; code?: string; params?: Record<string, unknown> }[]) : [];
    if (found.length) {
      const list = h("ul", { class: "issues run-warnings" });
      for (const w of found) {
        const words = ruleText(w.code, w.params ?? {}, (path) => path, lang()) ?? w.msg ?? "";
        list.append(h("li", { class: "warning", role: "note", "data-code": w.code ?? "" }, `${t("warning")}: ${w.field ? `${w.field}: ` : ""}${words}`));
      }
      this.body.append(list);
    }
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

// A done campaign's results: a histogram of each figure that varies, a figure against a varied
// value (scatter), the samples worst first with a link that opens one as a normal run, and the
// files. Plotly as the Run page draws it (plots/plots.ts: no network buttons).

import { type CampaignSummary, campaigns } from "../../api/campaigns";
import { lang, onLang, t } from "../../i18n";
import { type SamplesTable, finite, pairs, variedColumns, varyingFigures, worstFirst } from "../../model/campaignDraft";
import { fmtSci, localeOf } from "../../model/format";
import { histogram } from "../../model/histogram";
import { columnLabel, statusLabel } from "../../model/campaignLabels";
import { pack } from "../../model/packed";
import { COLORS, draw, layout, loadPlotly } from "../../plots/plots";
import { h } from "../../ui/dom";
import { plotFrame } from "../../ui/plotFrame";

const MAX_HISTOGRAMS = 12;
const TABLE_ROWS = 100;

const axis = (title: string) => ({ title: { text: title, standoff: 8 }, gridcolor: "#2a3142", zerolinecolor: "#3a4356", exponentformat: "power", automargin: true });

export class CampaignResults {
  readonly el: HTMLElement;
  private grid = h("div", { class: "plots-grid", id: "campaign-histograms" });
  private xSelect = h("select", { id: "campaign-scatter-x" });
  private ySelect = h("select", { id: "campaign-scatter-y" });
  private scatter = h("div", { class: "plot", id: "campaign-scatter" });
  private tableTitle = h("h3", {});
  private table = h("table", { class: "results-table campaign-table", id: "campaign-table" });
  private downloads = h("div", { class: "downloads" });
  private id = "";
  private samples: SamplesTable | null = null;
  private summary: CampaignSummary | null = null;
  private figures: string[] = [];
  /** histograms drawn (for the tests' probe) */
  drawn = 0;

  constructor() {
    this.el = h(
      "section",
      { class: "panel campaign-results", hidden: true, "aria-labelledby": "campaign-results-title" },
      h("h2", { id: "campaign-results-title", i18n: "campaignHistograms" }),
      this.downloads,
      this.grid,
      h("h3", { i18n: "campaignScatter" }),
      h(
        "div",
        { class: "pair-pick" },
        h("label", { class: "inline", for: "campaign-scatter-y" }, h("span", { i18n: "campaignScatterY" }), this.ySelect),
        h("label", { class: "inline", for: "campaign-scatter-x" }, h("span", { i18n: "campaignScatterX" }), this.xSelect),
      ),
      plotFrame(this.scatter, "campaignScatter"),
      this.tableTitle,
      h("div", { class: "campaign-table-wrap" }, this.table),
    );
    this.xSelect.addEventListener("change", () => void this.drawScatter());
    this.ySelect.addEventListener("change", () => void this.drawScatter());
    // axis titles, the table's heading and the numbers' decimal mark are in the page's language
    onLang(() => {
      if (this.samples && this.summary) void this.show(this.id, this.summary, this.samples);
    });
  }

  clear(): void {
    this.el.hidden = true;
    this.samples = null;
    this.summary = null;
    this.drawn = 0;
    this.grid.replaceChildren();
  }

  async show(id: string, summary: CampaignSummary, samples: SamplesTable): Promise<void> {
    this.id = id;
    this.samples = samples;
    this.summary = summary;
    const chosen = { x: this.xSelect.value, y: this.ySelect.value };
    const all = Object.keys(summary.figures ?? {});
    this.figures = varyingFigures(summary).slice(0, MAX_HISTOGRAMS);
    const varied = variedColumns(samples, all);
    this.el.hidden = false;
    this.downloads.replaceChildren(
      h("span", { i18n: "campaignDownloads" }),
      h("a", { class: "button", href: campaigns.url(id, "report"), target: "_blank", rel: "noopener", i18n: "campaignReport" }),
      h("a", { class: "button", href: campaigns.url(id, "summary"), download: "", i18n: "campaignSummaryFile" }),
      h("a", { class: "button", href: campaigns.url(id, "parquet"), download: "", i18n: "campaignParquetFile" }),
    );
    const l = lang();
    const label = (name: string) => columnLabel(name, l).label;
    const option = (name: string) => h("option", { value: name }, label(name));
    this.ySelect.replaceChildren(...this.figures.map(option));
    this.xSelect.replaceChildren(...varied.map(option));
    if (varied.includes(chosen.x)) this.xSelect.value = chosen.x; // a redraw keeps the user's choice
    if (this.figures.includes(chosen.y)) this.ySelect.value = chosen.y;
    this.renderTable(varied);
    const P = await loadPlotly();
    this.el.dataset.exportName = `campaign-${id.slice(0, 8)}`;
    const hosts = this.figures.map((name, k) => h("div", { class: "plot campaign-histogram", id: `campaign-hist-${k}`, dataset: { figure: name, exportName: `histogram-${name}` } }));
    this.grid.replaceChildren(...hosts.map((host) => plotFrame(host, "campaignHistograms")));
    this.drawn = 0;
    for (const [k, name] of this.figures.entries()) {
      const { label: title, scale } = columnLabel(name, l);
      const hist = histogram(finite(samples, name).map((v) => v * scale));
      const bars = { type: "bar", x: hist.centers, y: hist.counts, width: hist.width, marker: { color: COLORS[k % COLORS.length] }, name: title, hovertemplate: "%{x}: %{y}<extra></extra>" };
      await draw(P, hosts[k], [bars], layout("campaignHistograms", "campaignCount", { title: { text: title, font: { size: 13 }, x: 0.02 }, xaxis: axis(title), yaxis: axis(t("campaignCount")), hovermode: "closest", showlegend: false, bargap: 0.02 }));
      this.drawn++;
    }
    await this.drawScatter();
  }

  private async drawScatter(): Promise<void> {
    const s = this.samples;
    const x = this.xSelect.value;
    const y = this.ySelect.value;
    if (!s || !x || !y) return;
    const p = pairs(s, x, y);
    const l = lang();
    const cx = columnLabel(x, l);
    const cy = columnLabel(y, l);
    this.scatter.dataset.exportName = `scatter-${y}-${x}`;
    const P = await loadPlotly();
    const points = { type: "scatter", mode: "markers", x: p.x.map((v) => v * cx.scale), y: p.y.map((v) => v * cy.scale), text: p.k.map((k) => `#${k}`), marker: { color: COLORS[2], size: 5, opacity: 0.75 }, hovertemplate: "%{text}: %{x}, %{y}<extra></extra>" };
    await draw(P, this.scatter, [points], layout("campaignScatter", "campaignScatterY", { title: { text: `${cy.label} / ${cx.label}`, font: { size: 13 }, x: 0.02 }, xaxis: axis(cx.label), yaxis: axis(cy.label), hovermode: "closest", showlegend: false }));
  }

  private renderTable(varied: string[]): void {
    const s = this.samples!;
    const figure = this.figures.includes("attitude_error_deg") ? "attitude_error_deg" : (this.figures[0] ?? "attitude_error_deg");
    const l = lang();
    this.tableTitle.textContent = t("campaignTable", { figure: columnLabel(figure, l).label });
    const shownVaried = varied.slice(0, 4);
    const locale = localeOf(l);
    const head = h("tr", {}, h("th", { i18n: "campaignSampleCol" }), h("th", { i18n: "campaignStatusCol" }), h("th", {}, columnLabel(figure, l).label), ...shownVaried.map((c) => h("th", {}, columnLabel(c, l).label)), h("th", {}));
    const rows = worstFirst(s, figure, TABLE_ROWS).map((i) => {
      const k = Number(s.data.sample[i]);
      const value = (c: string) => {
        const v = s.data[c]?.[i];
        return typeof v === "number" ? fmtSci(v * columnLabel(c, l).scale, 4, locale) : String(v ?? "—");
      };
      const status = String(s.data.status?.[i] ?? "");
      const open = h("button", { type: "button", class: "link", "data-sample": String(k), i18n: "campaignOpenRun", "data-i18n-label": "campaignOpenRunLabel", args: { k } });
      open.addEventListener("click", () => void this.open(k));
      return h("tr", { "data-sample": String(k) }, h("td", {}, String(k)), h("td", { title: String(s.data.error?.[i] ?? ""), "data-status": status }, statusLabel(status, l)), h("td", {}, value(figure)), ...shownVaried.map((c) => h("td", {}, value(c))), h("td", {}, open));
    });
    this.table.replaceChildren(h("thead", {}, head), h("tbody", {}, ...rows));
  }

  /** sample k's realised scenario on the Run page, as a scenario not run yet (#/run?s=...) */
  private async open(k: number): Promise<void> {
    const scenario = await campaigns.sampleScenario(this.id, k);
    location.hash = `#/run?s=${await pack(scenario)}`;
  }
}

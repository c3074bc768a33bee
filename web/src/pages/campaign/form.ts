// The Campaign page's form: the base scenario, the dispersions (docs/campaigns.md's kinds), a grid
// sweep, samples and seed; Start and Cancel, the progress and the answer's issues at their fields.

import { type Key, lang, t } from "../../i18n";
import { type CampaignDraft, DEFAULT_DRAFT, type DraftField, type DraftIssue, buildCampaign, draftFieldOf, progressOf } from "../../model/campaignDraft";
import { fmt, fmtCount, fmtDuration, localeOf } from "../../model/format";
import { h } from "../../ui/dom";
import { messageText } from "../../i18n/messages";
import type { CampaignInfo } from "../../api/campaigns";
import type { ValidationIssue } from "../../api/client";

interface FieldSpec {
  id: DraftField;
  key: Key;
  text?: boolean;
}

const DISPERSION_FIELDS: FieldSpec[] = [
  { id: "thrustPct", key: "campaignThrustPct" },
  { id: "thrustWhich", key: "campaignThrustWhich", text: true },
  { id: "misalignDeg", key: "campaignMisalign" },
  { id: "jitterS", key: "campaignJitter" },
  { id: "rateSigma", key: "campaignRate" },
  { id: "massPct", key: "campaignMass" },
];
const GRID_FIELDS: FieldSpec[] = [
  { id: "gridPath", key: "campaignGridPath", text: true },
  { id: "gridValues", key: "campaignGridValues", text: true },
];
const RUN_FIELDS: FieldSpec[] = [
  { id: "samples", key: "campaignSamples" },
  { id: "seed", key: "campaignSeed" },
];

export class CampaignForm {
  readonly el: HTMLElement;
  readonly base: HTMLSelectElement = h("select", { id: "campaign-base" });
  readonly startButton = h("button", { type: "button", class: "primary", id: "campaign-start", i18n: "campaignStart" });
  readonly cancelButton = h("button", { type: "button", class: "danger", id: "campaign-cancel", i18n: "campaignCancel", disabled: true });
  readonly resumeButton = h("button", { type: "button", class: "secondary", id: "campaign-resume", i18n: "campaignResume", hidden: true });
  private inputs = new Map<DraftField, HTMLInputElement>();
  private errors = new Map<DraftField, HTMLElement>();
  private bar = h("div", { class: "bar-fill" });
  private progressText = h("p", { class: "status", id: "campaign-progress", "aria-live": "polite" });
  private status = h("p", { class: "status", id: "campaign-status", role: "status" });
  private issues = h("ul", { class: "issues", id: "campaign-issues" });

  constructor() {
    const group = (legend: Key, specs: FieldSpec[], hint?: Key) =>
      h("fieldset", { class: "campaign-group" }, h("legend", { i18n: legend }), ...specs.map((s) => this.field(s)), hint ? h("p", { class: "hint", i18n: hint }) : null);
    this.el = h(
      "section",
      { class: "panel campaign-form", "aria-labelledby": "campaign-title" },
      h("h2", { id: "campaign-title", i18n: "campaignTitle" }),
      h("p", { class: "hint", i18n: "campaignHint" }),
      h("label", { class: "field campaign-base", for: "campaign-base" }, h("span", { i18n: "campaignBase" }), this.base),
      group("campaignDispersions", DISPERSION_FIELDS, "campaignDispersionsHint"),
      group("campaignGrid", GRID_FIELDS, "campaignGridHint"),
      group("campaignRunGroup", RUN_FIELDS),
      h("div", { class: "buttons" }, this.startButton, this.cancelButton, this.resumeButton),
      h("div", { class: "progress-row" }, h("div", { class: "progress", role: "progressbar", "aria-valuemin": "0", "aria-valuemax": "100", id: "campaign-bar", "data-i18n-label": "campaignBar" }, this.bar)),
      this.progressText,
      this.status,
      this.issues,
    );
    this.load(DEFAULT_DRAFT);
  }

  private field(spec: FieldSpec): HTMLElement {
    const id = `campaign-${spec.id}`;
    const input = h("input", { id, class: spec.text ? "" : "num", inputmode: spec.text ? undefined : "decimal", autocomplete: "off", "aria-describedby": `${id}-error` });
    const error = h("span", { class: "error", id: `${id}-error` });
    this.inputs.set(spec.id, input);
    this.errors.set(spec.id, error);
    input.addEventListener("input", () => this.showIssues([]));
    return h("label", { class: "field", for: id }, h("span", { i18n: spec.key }), input, error);
  }

  load(d: CampaignDraft): void {
    for (const [k, input] of this.inputs) input.value = d[k];
  }

  draft(): CampaignDraft {
    const d = { ...DEFAULT_DRAFT };
    for (const [k, input] of this.inputs) d[k] = input.value;
    return d;
  }

  /** the body's dispersions, samples and seed; null (with the issues shown) when the form is wrong */
  built(maxSamples?: number) {
    const { body, issues } = buildCampaign(this.draft(), maxSamples);
    this.showIssues(issues);
    return body;
  }

  showIssues(issues: DraftIssue[]): void {
    for (const [k, el] of this.errors) {
      const mine = issues.filter((i) => i.field === k);
      el.textContent = mine.map((i) => t(i.key, i.args)).join("; ");
      this.inputs.get(k)!.setAttribute("aria-invalid", String(mine.length > 0));
    }
  }

  /** a 422 of the server: each issue at its field when the form has it, all of them in the list */
  showServerIssues(issues: ValidationIssue[]): void {
    this.shownIssues = issues;
    const words = (i: ValidationIssue) => messageText(i, (path) => this.label(path), lang());
    this.issues.replaceChildren(...issues.map((i) => h("li", {}, i.field ? `${this.label(i.field)}: ${words(i)}` : words(i))));
    for (const i of issues) {
      const f = draftFieldOf(i.field);
      if (f) {
        this.errors.get(f)!.textContent = words(i);
        this.inputs.get(f)!.setAttribute("aria-invalid", "true");
      }
    }
  }

  /** the server's issues on screen, worded again when the language changes */
  private shownIssues: ValidationIssue[] = [];

  relabel(): void {
    if (this.shownIssues.length) this.showServerIssues(this.shownIssues);
  }

  /** a body field as the form names it: the grid's path, a dispersion's path, samples, seed */
  private label(path: string): string {
    const grid = /^dispersions\.grid\.(.+)$/.exec(path);
    if (grid) return `${t("campaignGridPath")} «${grid[1]}»`;
    const vary = /^dispersions\.vary\.(.+)$/.exec(path);
    if (vary) return `«${vary[1]}»`;
    if (path === "samples") return t("campaignSamples");
    if (path === "seed") return t("campaignSeed");
    return path.replace(/^scenario\./, "");
  }

  clearMessages(): void {
    this.shownIssues = [];
    this.issues.replaceChildren();
    this.status.textContent = "";
    this.showIssues([]);
  }

  say(text: string): void {
    this.status.textContent = text;
  }

  /** the campaign's state: the bar, "5 of 20 samples · 3.1 samples/s", Start and Cancel */
  show(c: CampaignInfo | null, summary?: { ok: number; invalid: number; failed: number } | null): void {
    const running = !!c && (c.status === "queued" || c.status === "running");
    this.startButton.disabled = running;
    this.cancelButton.disabled = !running;
    // a campaign stopped part-way runs on from its saved chunks
    this.resumeButton.hidden = !c || !(c.status === "failed" || c.status === "cancelled");
    if (!c) {
      this.bar.style.width = "0";
      this.progressText.textContent = "";
      return;
    }
    const locale = localeOf(lang());
    const { fraction, etaS } = progressOf(c.done, c.total, c.samples_per_s);
    this.bar.style.width = `${(100 * fraction).toFixed(1)}%`;
    this.bar.parentElement!.setAttribute("aria-valuenow", (100 * fraction).toFixed(0));
    const rate = c.samples_per_s ? fmt(c.samples_per_s, 1, locale) : "–";
    this.progressText.textContent = t("campaignProgress", { done: fmtCount(c.done, locale), total: fmtCount(c.total, locale), rate }) + (running && etaS !== null ? ` · ${t("campaignEta", { eta: fmtDuration(etaS, locale) })}` : "");
    this.status.dataset.status = c.status;
    this.status.dataset.stage = c.stage ?? "";
    if (c.status === "done") {
      const s = summary ?? { ok: c.done, invalid: 0, failed: 0 };
      // what the user waited, from submission to done (the server's count, resumes summed)
      const waited = fmtDuration(c.elapsed_s ?? 0, locale);
      const time = (c.runs ?? 1) > 1 ? t("campaignResumed", { time: waited, runs: c.runs ?? 1 }) : waited;
      this.say(t("campaignState_done", { ok: fmtCount(s.ok, locale), invalid: fmtCount(s.invalid, locale), failed: fmtCount(s.failed, locale), time }));
    } else if (c.status === "failed") this.say(t("campaignState_failed", { error: c.error ?? "" }));
    else if (c.status === "cancelled") this.say(t("campaignState_cancelled", { done: fmtCount(c.done, locale) }));
    else if (c.stage === "writing") this.say(t("campaignWriting"));
    else this.say(c.status === "running" && (c.stage === "starting" || c.done === 0) ? t("campaignStarting") : t(`campaignState_${c.status}` as Key));
  }
}

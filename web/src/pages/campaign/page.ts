// The Campaign page: a Monte Carlo campaign of a base scenario (the Run page's, #/campaign?s=...,
// or a preset) on the server's cluster; its progress, cancel, and the results (results.ts).
// The open campaign is in the URL (#/campaign?id=ID), so a reload or a link finds it again.

import "./campaign.css";
import { type CampaignInfo, campaigns, isTerminal } from "../../api/campaigns";
import { ApiError, InvalidScenario, type Scenario, api } from "../../api/client";
import { onLang, t } from "../../i18n";
import { draftFromCampaign } from "../../model/campaignDraft";
import { unpack } from "../../model/packed";
import { h } from "../../ui/dom";
import type { Page } from "../page";
import { CampaignForm } from "./form";
import { CampaignResults } from "./results";

const POLL_MS = 300;
const FROM_RUN = "@run";

export class CampaignPage implements Page {
  readonly tools = h("div", {});
  readonly el: HTMLElement;
  private form = new CampaignForm();
  private results = new CampaignResults();
  private fromRun: Scenario | null = null;
  private current: CampaignInfo | null = null;
  private summary: { ok: number; invalid: number; failed: number } | null = null;
  private timer = 0;

  constructor() {
    this.el = h("main", { class: "campaign-layout", id: "main" }, this.form.el, this.results.el);
    this.form.startButton.addEventListener("click", () => void this.startCampaign());
    this.form.cancelButton.addEventListener("click", () => void this.cancel());
    this.form.resumeButton.addEventListener("click", () => void this.resume());
    // the progress line and the status are worded again in the new language
    onLang(() => {
      this.form.relabel();
      if (this.current) this.form.show(this.current, this.current.status === "done" ? this.summary : null);
    });
  }

  async start(): Promise<boolean> {
    const q = new URLSearchParams(location.hash.split("?")[1] ?? "");
    try {
      const packed = q.get("s");
      if (packed) this.fromRun = await unpack<Scenario>(packed).catch(() => null);
      const run = q.get("run");
      if (!this.fromRun && run) this.fromRun = (await api.run(run).catch(() => null))?.scenario as Scenario | null;
      const presets = await api.presets();
      const options = presets.map((p) => h("option", { value: p.name }, t("campaignBasePreset", { name: p.name })));
      if (this.fromRun) options.unshift(h("option", { value: FROM_RUN, i18n: "campaignBaseRun" }));
      this.form.base.replaceChildren(...options);
      this.form.base.value = this.fromRun ? FROM_RUN : presets.some((p) => p.name === "thesis") ? "thesis" : (presets[0]?.name ?? "");
      // the campaign the URL names, or one running now (started from another tab, before a reload)
      const id = q.get("id") ?? (await campaigns.list()).find((c) => !isTerminal(c.status))?.id;
      if (id) {
        // a reopened campaign's form shows its own samples, seed and dispersions
        const detail = await campaigns.get(id).catch(() => null);
        if (detail) this.form.load(draftFromCampaign(detail));
        await this.follow(id).catch(() => undefined);
      }
      else this.form.show(null);
    } catch {
      this.form.say(t("offline"));
      return false;
    }
    return true;
  }

  skipTarget(): void {
    this.form.startButton.focus();
  }

  probe(): Record<string, unknown> {
    return {
      campaign: () => this.current,
      histograms: () => this.results.drawn,
    };
  }

  private async baseScenario(): Promise<Scenario> {
    const v = this.form.base.value;
    return v === FROM_RUN && this.fromRun ? this.fromRun : api.preset(v);
  }

  private async startCampaign(): Promise<void> {
    this.form.clearMessages();
    const body = this.form.built();
    if (!body) return;
    this.form.startButton.disabled = true;
    this.results.clear();
    try {
      const created = await campaigns.create(await this.baseScenario(), body);
      for (const w of created.warnings ?? []) this.form.say(t("campaignWarning", { msg: w }));
      await this.follow(created.id);
    } catch (err) {
      this.form.startButton.disabled = false;
      if (err instanceof InvalidScenario) this.form.showServerIssues(err.issues);
      else if (err instanceof ApiError && err.status === 409) this.form.say(t("campaignBusy"));
      else this.form.say(String((err as Error).message ?? err));
    }
  }

  private async cancel(): Promise<void> {
    if (!this.current) return;
    this.form.cancelButton.disabled = true;
    try {
      this.show(await campaigns.cancel(this.current.id));
    } catch (err) {
      this.form.say(String((err as Error).message ?? err));
    }
  }

  private async resume(): Promise<void> {
    if (!this.current) return;
    this.form.clearMessages();
    try {
      const c = await campaigns.resume(this.current.id);
      this.current = null; // the next state is the resumed campaign's, whatever the last said
      await this.follow(c.id);
    } catch (err) {
      this.form.say(err instanceof ApiError && err.status === 409 ? t("campaignBusy") : String((err as Error).message ?? err));
    }
  }

  /** watch a campaign until it ends (polling its state), then show its results */
  private async follow(id: string): Promise<void> {
    clearTimeout(this.timer);
    const url = `#/campaign?id=${encodeURIComponent(id)}`;
    history.replaceState(null, "", url);
    const tick = async () => {
      let c: CampaignInfo;
      try {
        c = await campaigns.get(id);
      } catch (err) {
        this.form.say(String((err as Error).message ?? err));
        return;
      }
      if (this.current?.id !== id || !isTerminal(this.current.status)) this.show(c);
      if (!isTerminal(c.status)) this.timer = window.setTimeout(() => void tick(), POLL_MS);
      else if (c.status === "done") await this.showResults(c);
    };
    await tick();
  }

  private show(c: CampaignInfo): void {
    this.current = c;
    this.form.show(c);
  }

  private async showResults(c: CampaignInfo): Promise<void> {
    const [summary, samples] = await Promise.all([campaigns.summary(c.id), campaigns.samples(c.id)]);
    this.summary = summary as never;
    this.form.show(c, this.summary);
    await this.results.show(c.id, summary, samples);
    this.el.dataset.results = "shown";
  }
}

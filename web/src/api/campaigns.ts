// The campaign endpoints of impulso's server (docs/campaigns.md, "From the web app and the API").

import { type Scenario, check } from "./client";
import type { components } from "./types.gen";
import type { CampaignBody, SamplesTable } from "../model/campaignDraft";

type S = components["schemas"];
export type CampaignInfo = S["CampaignInfo"];
export type CampaignDetail = S["CampaignDetail"];
export type CampaignCreated = S["CampaignCreated"];
// summary.json's shape is docs/campaigns.md's; the server passes it through as JSON
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type CampaignSummary = Record<string, any>;

const post = (body?: unknown): RequestInit => ({
  method: "POST",
  headers: { "content-type": "application/json" },
  body: body === undefined ? undefined : JSON.stringify(body),
});

const base = (id: string) => `/api/campaigns/${encodeURIComponent(id)}`;

export const campaigns = {
  async create(scenario: Scenario, body: CampaignBody): Promise<CampaignCreated> {
    return (await check(await fetch("/api/campaigns", post({ scenario, ...body })))).json();
  },
  async list(): Promise<CampaignInfo[]> {
    return (await check(await fetch("/api/campaigns"))).json();
  },
  async get(id: string): Promise<CampaignDetail> {
    return (await check(await fetch(base(id)))).json();
  },
  async cancel(id: string): Promise<CampaignInfo> {
    return (await check(await fetch(`${base(id)}/cancel`, post()))).json();
  },
  async resume(id: string): Promise<CampaignInfo> {
    return (await check(await fetch(`${base(id)}/resume`, post()))).json();
  },
  async summary(id: string): Promise<CampaignSummary> {
    return (await check(await fetch(`${base(id)}/summary`))).json();
  },
  async samples(id: string): Promise<SamplesTable> {
    return (await check(await fetch(`${base(id)}/samples?format=json`))).json();
  },
  async sampleScenario(id: string, k: number): Promise<Scenario> {
    return (await check(await fetch(`${base(id)}/samples/${k}/scenario`))).json();
  },
  url(id: string, what: "report" | "summary" | "parquet"): string {
    if (what === "report") return `${base(id)}/report.png`;
    return what === "summary" ? `${base(id)}/summary?download=1` : `${base(id)}/samples?format=parquet`;
  },
};

export const isTerminal = (status: string): boolean => status === "done" || status === "failed" || status === "cancelled";

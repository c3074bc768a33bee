// The HTTP API of impulso's server (types generated from schema/openapi.json).

import type { components } from "./types.gen";
import type { Series } from "../model/timeseries";

type S = components["schemas"];
export type Scenario = S["Scenario"];
export type RunInfo = S["RunInfo"];
export type RunDetail = S["RunDetail"];
export type RunCreated = S["RunCreated"];
export type CompareCreated = S["CompareCreated"];
export type ProgressEvent = S["ProgressEvent"];
export type ValidationIssue = S["ValidationIssue"];
export type PresetInfo = S["PresetInfo"];
// summary.json's shape is docs/scenario.md's; the server passes it through as JSON
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type Summary = Record<string, any>;

/** a 422: the issues, each naming its field */
export class InvalidScenario extends Error {
  constructor(public issues: ValidationIssue[]) {
    super(issues.map((i) => (i.field ? `${i.field}: ${i.msg}` : i.msg)).join("\n"));
  }
}

export class ApiError extends Error {
  constructor(
    public status: number,
    message: string,
  ) {
    super(message);
  }
}

async function check(r: Response): Promise<Response> {
  if (r.ok) return r;
  let body: unknown = null;
  try {
    body = await r.json();
  } catch {
    /* not JSON */
  }
  const detail = (body as { detail?: unknown } | null)?.detail;
  if (r.status === 422 && Array.isArray(detail)) throw new InvalidScenario(detail as ValidationIssue[]);
  throw new ApiError(r.status, typeof detail === "string" ? detail : `${r.status} ${r.statusText}`);
}

const json = (body: unknown): RequestInit => ({
  method: "POST",
  headers: { "content-type": "application/json" },
  body: JSON.stringify(body),
});

export const api = {
  async presets(): Promise<PresetInfo[]> {
    return (await check(await fetch("/api/presets"))).json();
  },
  async preset(name: string): Promise<Scenario> {
    return (await check(await fetch(`/api/presets/${encodeURIComponent(name)}`))).json();
  },
  async createRun(scenario: Scenario): Promise<RunCreated> {
    return (await check(await fetch("/api/runs", json(scenario)))).json();
  },
  async compare(scenario: Scenario): Promise<CompareCreated> {
    return (await check(await fetch("/api/compare", json(scenario)))).json();
  },
  async validate(scenario: Scenario): Promise<void> {
    await check(await fetch("/api/scenarios/validate", json(scenario)));
  },
  async runs(): Promise<RunInfo[]> {
    return (await check(await fetch("/api/runs"))).json();
  },
  async run(id: string): Promise<RunDetail> {
    return (await check(await fetch(`/api/runs/${id}`))).json();
  },
  async rename(id: string, name: string): Promise<RunInfo> {
    return (await check(await fetch(`/api/runs/${id}`, { ...json({ name }), method: "PATCH" }))).json();
  },
  async cancel(id: string): Promise<RunInfo> {
    return (await check(await fetch(`/api/runs/${id}/cancel`, { method: "POST" }))).json();
  },
  async remove(id: string): Promise<void> {
    await check(await fetch(`/api/runs/${id}`, { method: "DELETE" }));
  },
  async summary(id: string): Promise<Summary> {
    return (await check(await fetch(`/api/runs/${id}/summary`))).json();
  },
  async timeseries(id: string, maxPoints = 20000): Promise<Series> {
    return (await check(await fetch(`/api/runs/${id}/timeseries?format=json&max_points=${maxPoints}`))).json();
  },
  async importYaml(text: string): Promise<Scenario> {
    return (
      await check(await fetch("/api/scenarios/import", { method: "POST", headers: { "content-type": "application/yaml" }, body: text }))
    ).json();
  },
  async exportYaml(scenario: Scenario): Promise<string> {
    return (await check(await fetch("/api/scenarios/export", json(scenario)))).text();
  },
  downloadUrl(id: string, what: "csv" | "parquet" | "summary" | "report"): string {
    if (what === "report") return `/api/runs/${id}/report.png`;
    return what === "summary" ? `/api/runs/${id}/summary?download=1` : `/api/runs/${id}/timeseries?format=${what}`;
  },
};

/** Follow a run's progress (server-sent events) until it ends; resolves with the last event. */
export function follow(id: string, onProgress: (e: ProgressEvent) => void): { done: Promise<ProgressEvent>; close: () => void } {
  let source: EventSource | null = null;
  let closed = false;
  const done = new Promise<ProgressEvent>((resolve, reject) => {
    const terminal = (e: ProgressEvent) => e.status === "done" || e.status === "failed" || e.status === "cancelled";
    source = new EventSource(`/api/runs/${id}/events`);
    source.addEventListener("progress", (msg) => {
      const e = JSON.parse((msg as MessageEvent).data) as ProgressEvent;
      onProgress(e);
      if (terminal(e)) {
        source?.close();
        resolve(e);
      }
    });
    source.onerror = async () => {
      // the stream broke (server restarted, proxy): ask once where the run stands
      if (closed) return;
      source?.close();
      try {
        const run = await api.run(id);
        const e = { id, status: run.status, progress: run.progress, error: run.error } as ProgressEvent;
        if (terminal(e)) {
          onProgress(e);
          resolve(e);
        } else {
          const again = follow(id, onProgress);
          again.done.then(resolve, reject);
        }
      } catch (err) {
        reject(err);
      }
    };
  });
  return {
    done,
    close: () => {
      closed = true;
      source?.close();
    },
  };
}

// The HTTP API of impulso's server (types generated from schema/openapi.json).

import type { components } from "./types.gen";
import type { Series } from "../model/timeseries";
import { seriesFromArrow } from "./arrowSeries";

type S = components["schemas"];
export type Scenario = S["Scenario"];
export type RunInfo = S["RunInfo"];
export type RunDetail = S["RunDetail"];
export type RunCreated = S["RunCreated"];
export type CompareCreated = S["CompareCreated"];
export type ProgressEvent = S["ProgressEvent"];
export type ValidationIssue = S["ValidationIssue"];
export type PresetInfo = S["PresetInfo"];
export type ValidationReport = S["ValidationReport"];
// summary.json's shape is docs/scenario.md's; the server passes it through as JSON
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type Summary = Record<string, any>;
export type ScenarioWarning = components["schemas"]["ScenarioWarning"];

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

export async function check(r: Response): Promise<Response> {
  if (r.ok) return r;
  let body: unknown = null;
  try {
    body = await r.json();
  } catch {
    /* not JSON */
  }
  const detail = (body as { detail?: unknown } | null)?.detail;
  if (r.status === 422 && Array.isArray(detail)) throw new InvalidScenario(detail as ValidationIssue[]);
  // Every error answer names its field or reason: `detail` is a string or a list of issues.
  const message =
    typeof detail === "string"
      ? detail
      : Array.isArray(detail) && detail.length
        ? (detail as { msg?: string; field?: string }[]).map((d) => (d.field ? `${d.field}: ${d.msg}` : d.msg)).join("; ")
        : `${r.status} ${r.statusText}`;
  throw new ApiError(r.status, message);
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
  /** Resolves with the scenario's warnings (valid, but worth a word); rejects when it is invalid.
   * Asks for a report (a 200 either way): an invalid scenario as the user types is no error, and
   * a 422 would be logged in the browser's console. */
  async validate(scenario: Scenario): Promise<ScenarioWarning[]> {
    const res = await check(await fetch("/api/scenarios/validate?report=1", json(scenario)));
    const body = (await res.json()) as ValidationReport;
    if (!body.ok) throw new InvalidScenario(body.issues ?? []);
    return body.warnings ?? [];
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
  /** the time series as Arrow IPC (typed float64 columns: no JSON text to write or parse) */
  async timeseries(id: string, maxPoints = 20000): Promise<Series> {
    const r = await check(await fetch(`/api/runs/${id}/timeseries?format=arrow&max_points=${maxPoints}`));
    return seriesFromArrow(new Uint8Array(await r.arrayBuffer()));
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

/** Follow a run's progress (server-sent events) until it ends; resolves with the last event.
 * The stream is read with XMLHttpRequest to its end (the server ends it after the terminal
 * event): in Chromium a fetch body read to its end, and an EventSource closed on the last
 * event, are both reported as net::ERR_ABORTED; an XHR that loads to its end is not. */
export function follow(id: string, onProgress: (e: ProgressEvent) => void): { done: Promise<ProgressEvent>; close: () => void } {
  let closed = false;
  let current: XMLHttpRequest | null = null;
  const terminal = (e: ProgressEvent) => e.status === "done" || e.status === "failed" || e.status === "cancelled";
  /** one connection: the events as they come, resolving with the last once the server ends it */
  const stream = () =>
    new Promise<{ last: ProgressEvent | null; status: number }>((resolve) => {
      const xhr = new XMLHttpRequest();
      current = xhr;
      let read = 0;
      let last: ProgressEvent | null = null;
      const take = () => {
        const text = xhr.responseText;
        let cut: RegExpExecArray | null;
        const sep = /\r?\n\r?\n/g;
        sep.lastIndex = read;
        while ((cut = sep.exec(text)) !== null) {
          const block = text.slice(read, cut.index);
          read = sep.lastIndex;
          const event = parseEvent(block);
          if (event) {
            last = event;
            onProgress(event);
          }
        }
      };
      xhr.open("GET", `/api/runs/${id}/events`);
      xhr.setRequestHeader("accept", "text/event-stream");
      xhr.onprogress = take;
      xhr.onloadend = () => {
        if (xhr.status === 200) take();
        resolve({ last, status: xhr.status });
      };
      xhr.send();
    });
  const done = (async (): Promise<ProgressEvent> => {
    for (let attempt = 0; ; attempt++) {
      const { last, status } = await stream();
      if (closed) throw new Error("closed");
      if (status === 404) throw new ApiError(404, `no run ${id}`);
      if (last && terminal(last)) return last;
      // the stream broke (server restarted, proxy): ask where the run stands
      const run = await api.run(id);
      const e = { id, status: run.status, progress: run.progress, error: run.error } as ProgressEvent;
      if (terminal(e)) {
        onProgress(e);
        return e;
      }
      await new Promise((r) => setTimeout(r, Math.min(2000, 100 * 2 ** attempt)));
    }
  })();
  return {
    done,
    close: () => {
      closed = true;
      current?.abort();
    },
  };
}

/** the data of one server-sent event named `progress`, or null for another block (a ping) */
export function parseEvent(block: string): ProgressEvent | null {
  if (!/^event:\s*progress/m.test(block)) return null;
  const data = block
    .split(/\r?\n/)
    .filter((l) => l.startsWith("data:"))
    .map((l) => l.slice(5).trimStart())
    .join("\n");
  return data ? (JSON.parse(data) as ProgressEvent) : null;
}

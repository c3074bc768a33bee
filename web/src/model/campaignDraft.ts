// The Campaign page's form as data: the dispersions the form offers (docs/campaigns.md), turned
// into the dispersions POST /api/campaigns takes, each problem at the form's field; and what the
// results need (the figures that vary, the varied columns, the sample table's order). No DOM.

import type { Lang } from "../i18n";
import { readNumber, readNumbers } from "./numberText";

/** an empty text is "not dispersed"; numbers as the user typed them */
export interface CampaignDraft {
  /** σ of each thruster's real thrust, % of its table value */
  thrustPct: string;
  /** which thrusters (comma-separated numbers); empty: every thruster */
  thrustWhich: string;
  /** half-angle of each thruster's misalignment cone, deg */
  misalignDeg: string;
  /** σ of every firing's start time (the firing moves whole), s */
  jitterS: string;
  /** σ of each initial rate component, rad/s */
  rateSigma: string;
  /** σ of the mass, % of its value */
  massPct: string;
  /** a grid sweep: a field path and its values (comma- or space-separated numbers) */
  gridPath: string;
  gridValues: string;
  samples: string;
  seed: string;
}

export const DEFAULT_DRAFT: CampaignDraft = {
  thrustPct: "5",
  thrustWhich: "",
  misalignDeg: "0.5",
  jitterS: "0.002",
  rateSigma: "0.001",
  massPct: "",
  gridPath: "",
  gridValues: "",
  samples: "100",
  seed: "0",
};

export type DraftField = keyof CampaignDraft;

/** a problem of the form: the field, a message key and its arguments */
export interface DraftIssue {
  field: DraftField;
  key: "campaignNeedPositive" | "campaignNeedInteger" | "campaignNeedThrusters" | "campaignNeedValues" | "campaignNeedPath" | "campaignNothingVaried" | "campaignTooMany";
  args?: Record<string, string | number>;
}

export interface Dispersions {
  vary: Record<string, unknown>;
  grid?: Record<string, number[]>;
}

export interface CampaignBody {
  dispersions: Dispersions;
  samples: number;
  seed: number;
}

/** a positive finite number (in the page's language: 0,5 in Spanish), or null for an empty
 * text; undefined when it is not one */
function positive(text: string, lang?: Lang): number | null | undefined {
  if (!text.trim()) return null;
  const x = readNumber(text, lang);
  return Number.isFinite(x) && x > 0 ? x : undefined;
}

/** "1, 2 3" -> [1, 2, 3] (commas, semicolons or spaces between; in Spanish a comma between
 * digits is the decimal mark); null when any item is not a number */
export function parseNumbers(text: string, lang?: Lang): number[] | null {
  return readNumbers(text, lang);
}

function integer(text: string, lo: number, hi: number): number | undefined {
  const s = text.trim();
  if (!/^\d+$/.test(s)) return undefined;
  const n = Number(s);
  return n >= lo && n <= hi ? n : undefined;
}

/** the request's dispersions, samples and seed, or the form's problems */
export function buildCampaign(d: CampaignDraft, maxSamples = 20_000, lang?: Lang): { body: CampaignBody | null; issues: DraftIssue[] } {
  const issues: DraftIssue[] = [];
  const vary: Record<string, unknown> = {};
  const number = (field: DraftField, make: (x: number) => [string, unknown][]) => {
    const x = positive(d[field], lang);
    if (x === undefined) issues.push({ field, key: "campaignNeedPositive" });
    else if (x !== null) for (const [path, dist] of make(x)) vary[path] = dist;
  };
  number("thrustPct", (x) => {
    const which = d.thrustWhich.trim();
    if (!which) return [["thrusters.thrust_N", { normal: { sigma_pct: x } }]];
    const ids = parseNumbers(which, lang);
    if (!ids || !ids.length || !ids.every((k) => Number.isInteger(k) && k >= 1)) {
      issues.push({ field: "thrustWhich", key: "campaignNeedThrusters" });
      return [];
    }
    return [...new Set(ids)].map((k) => [`thrusters.thrust_N[${k}]`, { normal: { sigma_pct: x } }]);
  });
  number("misalignDeg", (x) => [["thrusters.misalignment_deg", { cone: { half_angle_deg: x } }]]);
  number("jitterS", (x) => [["firings[*].start_s", { jitter: { sigma_s: x } }]]);
  number("rateSigma", (x) => [["attitude.rate_rad_s", { normal: { sigma: x } }]]);
  number("massPct", (x) => [["spacecraft.mass_kg", { normal: { sigma_pct: x } }]]);
  let grid: Record<string, number[]> | undefined;
  const path = d.gridPath.trim();
  const values = d.gridValues.trim();
  if (path || values) {
    const xs = parseNumbers(values, lang);
    if (!path) issues.push({ field: "gridPath", key: "campaignNeedPath" });
    if (!xs || !xs.length) issues.push({ field: "gridValues", key: "campaignNeedValues" });
    else if (path) grid = { [path]: xs };
  }
  if (!Object.keys(vary).length && !grid && !issues.length) issues.push({ field: "thrustPct", key: "campaignNothingVaried" });
  const samples = integer(d.samples, 1, maxSamples);
  if (samples === undefined) issues.push({ field: "samples", key: "campaignNeedInteger", args: { min: 1, max: maxSamples } });
  else if (grid && samples * grid[Object.keys(grid)[0]].length > maxSamples)
    issues.push({ field: "samples", key: "campaignTooMany", args: { n: samples * grid[Object.keys(grid)[0]].length, max: maxSamples } });
  const seed = integer(d.seed, 0, Number.MAX_SAFE_INTEGER);
  if (seed === undefined) issues.push({ field: "seed", key: "campaignNeedInteger", args: { min: 0, max: Number.MAX_SAFE_INTEGER } });
  if (issues.length || samples === undefined || seed === undefined) return { body: null, issues };
  return { body: { dispersions: grid ? { vary, grid } : { vary }, samples, seed }, issues };
}

/** the form of a campaign the server has (a reopened one): the request's dispersions, samples and
 * seed, as buildCampaign would have made them; what the form cannot show is left empty */
export function draftFromCampaign(c: { dispersions?: Record<string, unknown> | null; samples?: number | null; seed?: number | null }): CampaignDraft {
  const d: CampaignDraft = { ...DEFAULT_DRAFT, thrustPct: "", misalignDeg: "", jitterS: "", rateSigma: "", massPct: "" };
  const vary = ((c.dispersions as { vary?: Record<string, Record<string, Record<string, number>>> } | undefined)?.vary ?? {}) as Record<string, Record<string, Record<string, number>>>;
  const which: string[] = [];
  for (const [path, dist] of Object.entries(vary)) {
    const m = /^thrusters\.thrust_N(?:\[(\d+)\])?$/.exec(path);
    if (m && dist.normal?.sigma_pct !== undefined) {
      d.thrustPct = String(dist.normal.sigma_pct);
      if (m[1]) which.push(m[1]);
    } else if (path === "thrusters.misalignment_deg" && dist.cone) d.misalignDeg = String(dist.cone.half_angle_deg);
    else if (path === "firings[*].start_s" && dist.jitter) d.jitterS = String(dist.jitter.sigma_s);
    else if (path === "attitude.rate_rad_s" && dist.normal?.sigma !== undefined) d.rateSigma = String(dist.normal.sigma);
    else if (path === "spacecraft.mass_kg" && dist.normal?.sigma_pct !== undefined) d.massPct = String(dist.normal.sigma_pct);
  }
  d.thrustWhich = which.join(", ");
  const grid = Object.entries(((c.dispersions as { grid?: Record<string, number[]> } | undefined)?.grid ?? {}) as Record<string, number[]>)[0];
  d.gridPath = grid?.[0] ?? "";
  d.gridValues = grid?.[1]?.join(" ") ?? "";
  const dispersed = c.dispersions as { samples?: number; seed?: number } | undefined;
  d.samples = String(c.samples ?? dispersed?.samples ?? DEFAULT_DRAFT.samples);
  d.seed = String(c.seed ?? dispersed?.seed ?? DEFAULT_DRAFT.seed);
  return d;
}

/** which form field a server issue (field `dispersions.vary.thrusters.thrust_N[3]`, `samples`) belongs to */
export function draftFieldOf(serverField: string): DraftField | null {
  const f = serverField.replace(/^dispersions\.(vary|grid)\./, "");
  if (serverField === "samples") return "samples";
  if (serverField === "seed") return "seed";
  if (serverField.startsWith("dispersions.grid")) return "gridPath";
  if (f.startsWith("thrusters.thrust_N")) return "thrustPct";
  if (f.startsWith("thrusters.misalignment_deg")) return "misalignDeg";
  if (f.startsWith("firings")) return "jitterS";
  if (f.startsWith("attitude.rate_rad_s")) return "rateSigma";
  if (f.startsWith("spacecraft.mass_kg")) return "massPct";
  return null;
}

export interface SamplesTable {
  columns: string[];
  data: Record<string, (number | string | null)[]>;
}

const NOT_VARIED = new Set(["sample", "status", "error"]);

/** the realised columns (the varied paths), in the table's order */
export function variedColumns(t: SamplesTable, figures: string[]): string[] {
  const fig = new Set(figures);
  return t.columns.filter((c) => !NOT_VARIED.has(c) && !fig.has(c));
}

/** the figures worth a histogram: numbers that vary over the samples that ran */
export function varyingFigures(summary: { figures?: Record<string, { count?: number; std?: number }> }): string[] {
  return Object.entries(summary.figures ?? {})
    .filter(([, s]) => (s.count ?? 0) > 1 && (s.std ?? 0) > 0)
    .map(([name]) => name);
}

/** finite (x, y) pairs of two columns, with their sample numbers */
export function pairs(t: SamplesTable, x: string, y: string): { x: number[]; y: number[]; k: number[] } {
  const out = { x: [] as number[], y: [] as number[], k: [] as number[] };
  const xs = t.data[x] ?? [];
  const ys = t.data[y] ?? [];
  const ks = t.data.sample ?? [];
  for (let i = 0; i < xs.length; i++) {
    const a = xs[i];
    const b = ys[i];
    if (typeof a === "number" && typeof b === "number" && Number.isFinite(a) && Number.isFinite(b)) {
      out.x.push(a);
      out.y.push(b);
      out.k.push(Number(ks[i] ?? i));
    }
  }
  return out;
}

/** finite values of a column */
export function finite(t: SamplesTable, column: string): number[] {
  return (t.data[column] ?? []).filter((v): v is number => typeof v === "number" && Number.isFinite(v));
}

/** row indices, worst first by `figure` (failed and invalid samples first of all), at most `limit` */
export function worstFirst(t: SamplesTable, figure: string, limit = 200): number[] {
  const ys = t.data[figure] ?? [];
  const status = t.data.status ?? [];
  const score = (i: number) => (status[i] !== "ok" ? Infinity : typeof ys[i] === "number" && Number.isFinite(ys[i] as number) ? (ys[i] as number) : -Infinity);
  return [...ys.keys()].sort((a, b) => score(b) - score(a) || a - b).slice(0, limit);
}

/** "done of total", rate and time left of a campaign's progress */
export function progressOf(done: number, total: number, samplesPerS: number | null | undefined): { fraction: number; etaS: number | null } {
  const fraction = total > 0 ? Math.min(1, done / total) : 0;
  const etaS = samplesPerS && samplesPerS > 0 && done < total ? (total - done) / samplesPerS : null;
  return { fraction, etaS };
}

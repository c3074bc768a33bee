// The server's messages about the environment's fields, to the controls that show them. Pure.
//
// A choice between shapes (`shape: facets | {cannonball: ...}`, `space_weather: constants |
// {file}`) is a union in the schema: the server reports every branch it tried, each under the
// branch's type name (`environment.srp.shape.SrpCannonball.cannonball.cr`), and the literal it
// did not match (`environment.srp.shape: must be one of 'facets'`). Only the branch the form
// sent is news.

import type { ValidationIssue } from "../api/client";

/** a union branch's type name in a path: a capitalised segment (`SrpCannonball`) */
const BRANCH = /^[A-Z]\w*$/;

function segments(path: string): string[] {
  return path.split(".");
}

/** the path without its union branches' type names */
export function stripBranches(path: string): string {
  return segments(path)
    .filter((p) => !BRANCH.test(p))
    .join(".");
}

/** the path up to its first branch name, and that name (null when it has none) */
function branchOf(path: string): { parent: string; branch: string } | null {
  const parts = segments(path);
  const k = parts.findIndex((p) => BRANCH.test(p));
  return k < 0 ? null : { parent: parts.slice(0, k).join("."), branch: parts[k] };
}

/** the issues the user can act on: of a union's branches, the one whose shape the form sent
 * (no field missing or unknown there), without the literal the other branch wanted; paths
 * without branch names */
export function pruneBranches<T extends ValidationIssue>(issues: T[]): T[] {
  const misfit = (i: T) => i.code === "required" || i.code === "unknown_field";
  const byParent = new Map<string, Map<string, T[]>>();
  for (const i of issues) {
    const b = branchOf(i.field);
    if (!b) continue;
    const branches = byParent.get(b.parent) ?? new Map<string, T[]>();
    branches.set(b.branch, [...(branches.get(b.branch) ?? []), i]);
    byParent.set(b.parent, branches);
  }
  const dropped = new Set<T>();
  for (const branches of byParent.values()) {
    const fitting = [...branches.values()].filter((list) => !list.some(misfit));
    if (fitting.length === 0 || fitting.length === branches.size) continue;
    for (const list of branches.values()) if (list.some(misfit)) list.forEach((i) => dropped.add(i));
  }
  const kept = issues.filter((i) => !dropped.has(i));
  const out: T[] = [];
  for (const i of kept) {
    const field = stripBranches(i.field);
    // "must be one of 'facets'" beside a message deeper down: the form sent the other branch
    const deeper = kept.some((o) => o !== i && stripBranches(o.field).startsWith(`${field}.`));
    if (i.code === "one_of" && deeper) continue;
    if (out.some((o) => o.field === field && o.msg === i.msg)) continue;
    out.push({ ...i, field });
  }
  return out;
}

/** whether the Environment part of the form shows this path (the gravity field does not: the
 * gravity model's fields do) */
export function isEnvironmentPath(path: string): boolean {
  if (/^environment\.(gravity|gravity_gradient|eop)\b/.test(path)) return false;
  return /^(environment|spacecraft\.(surface|facets)|output)(\.|\[|$)/.test(path);
}

const SIMPLE: Record<string, string> = {
  "environment.third_bodies": "env-sun",
  "environment.drag": "env-drag",
  "environment.drag.atmosphere": "env-drag",
  "environment.drag.harris_priester_n": "env-drag",
  "environment.drag.space_weather": "env-f107",
  "environment.drag.space_weather.f107": "env-f107",
  "environment.drag.space_weather.f107a": "env-f107a",
  "environment.drag.space_weather.ap": "env-ap",
  "environment.drag.space_weather.file": "env-drag",
  "environment.drag.shape": "env-drag-shape",
  "environment.drag.shape.cannonball": "env-drag-area",
  "environment.drag.shape.cannonball.area_m2": "env-drag-area",
  "environment.drag.shape.cannonball.cd": "env-drag-cd",
  "environment.srp": "env-srp",
  "environment.srp.shape": "env-srp",
  "environment.srp.shape.cannonball": "env-srp-area",
  "environment.srp.shape.cannonball.area_m2": "env-srp-area",
  "environment.srp.shape.cannonball.cr": "env-srp-cr",
  "environment.srp.shadow": "env-shadow",
  "environment.magnetic": "env-magnetic",
  "environment.magnetic.model": "env-magnetic",
  "environment.magnetic.residual_dipole_A_m2": "env-dipole-0",
  "environment.update_s": "env-update",
  "spacecraft.surface": "env-surf-cd",
  "spacecraft.surface.cd": "env-surf-cd",
  "spacecraft.surface.specular": "env-surf-specular",
  "spacecraft.surface.diffuse": "env-surf-diffuse",
  "spacecraft.facets": "env-panel-add",
  output: "env-forces",
  "output.forces": "env-forces",
};

const PANEL_FIELDS: Record<string, string> = { area_m2: "area", normal_b: "normal", centre_m: "centre", cd: "cd", specular: "specular", diffuse: "diffuse" };

/** the id of the control that shows a scenario path of the environment, null when none does */
export function environmentInputId(path: string): string | null {
  const p = stripBranches(path);
  if (SIMPLE[p]) return SIMPLE[p];
  if (/^environment\.third_bodies\[\d+\]$/.test(p)) return "env-sun";
  const dip = /^environment\.magnetic\.residual_dipole_A_m2\[(\d)\]$/.exec(p);
  if (dip) return `env-dipole-${dip[1]}`;
  const panel = /^spacecraft\.facets\[(\d+)\](?:\.(\w+)(?:\[(\d)\])?)?$/.exec(p);
  if (panel) {
    const [, k, field, i] = panel;
    if (!field) return `env-p${k}-area`;
    const name = PANEL_FIELDS[field];
    if (!name) return null;
    return name === "normal" || name === "centre" ? `env-p${k}-${name}-${i ?? 0}` : `env-p${k}-${name}`;
  }
  return null;
}

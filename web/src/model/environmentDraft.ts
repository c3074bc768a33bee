// The real environment's part of the form (docs/environment.md): third bodies, drag, SRP, the
// magnetic field, the box's surface, the deployed panels, the update step and the force columns,
// as the text the user typed, and both translations. Pure: no DOM here.
//
// A scenario that had none of these keys gets none back while they keep their defaults: a
// preset or an imported file round-trips unchanged (what the server fills in is the same).

import type { Scenario } from "../api/client";
import { num } from "./form";

export type Vec3Text = [string, string, string];
export const ATMOSPHERES = ["exponential", "harris_priester", "nrlmsise00"] as const;
export type Atmosphere = (typeof ATMOSPHERES)[number];
export const SHADOWS = ["conical", "cylindrical", "none"] as const;
export type Shadow = (typeof SHADOWS)[number];

export interface PanelDraft {
  area: string;
  normal: Vec3Text;
  centre: Vec3Text;
  cd: string;
  specular: string;
  diffuse: string;
}

export interface EnvironmentDraft {
  sun: boolean;
  moon: boolean;
  drag: "off" | Atmosphere;
  f107: string;
  f107a: string;
  ap: string;
  /** a CSSI space-weather file the scenario names: kept as it is, the constants unused */
  weatherFile: string | null;
  dragShape: "facets" | "cannonball";
  dragArea: string;
  dragCd: string;
  srp: "off" | "facets" | "cannonball";
  srpArea: string;
  srpCr: string;
  shadow: Shadow;
  magnetic: boolean;
  dipole: Vec3Text;
  surfaceCd: string;
  surfaceSpecular: string;
  surfaceDiffuse: string;
  panels: PanelDraft[];
  update: string;
  forces: boolean;
}

// the scenario's defaults (python/impulso/scenario/environment.py); the balls' area is the
// face of the thesis's 10 cm cube
export const DEFAULT_ENVIRONMENT: EnvironmentDraft = {
  sun: false,
  moon: false,
  drag: "off",
  f107: "150",
  f107a: "150",
  ap: "15",
  weatherFile: null,
  dragShape: "facets",
  dragArea: "0.01",
  dragCd: "2.2",
  srp: "off",
  srpArea: "0.01",
  srpCr: "1.5",
  shadow: "conical",
  magnetic: false,
  dipole: ["0", "0", "0"],
  surfaceCd: "2.2",
  surfaceSpecular: "0.1",
  surfaceDiffuse: "0.2",
  panels: [],
  update: "",
  forces: false,
};

export function newPanel(): PanelDraft {
  return { area: "0.01", normal: ["0", "1", "0"], centre: ["0", "0.1", "0"], cd: "2.2", specular: "0.1", diffuse: "0.2" };
}

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Json = any;

const text = (x: unknown, fallback: string): string => (typeof x === "number" ? String(x) : typeof x === "string" ? x : fallback);
const vec = (v: unknown, fallback: Vec3Text): Vec3Text =>
  Array.isArray(v) && v.length === 3 ? [text(v[0], fallback[0]), text(v[1], fallback[1]), text(v[2], fallback[2])] : [...fallback];

export function environmentDraft(sc: Scenario | null | undefined): EnvironmentDraft {
  const s = (sc ?? {}) as Json;
  const env = s.environment ?? {};
  const d = structuredClone(DEFAULT_ENVIRONMENT);
  const bodies: unknown[] = Array.isArray(env.third_bodies) ? env.third_bodies : [];
  d.sun = bodies.includes("sun");
  d.moon = bodies.includes("moon");
  if (env.drag) {
    d.drag = ATMOSPHERES.includes(env.drag.atmosphere) ? env.drag.atmosphere : "nrlmsise00";
    const w = env.drag.space_weather ?? {};
    if (typeof w.file === "string") d.weatherFile = w.file;
    d.f107 = text(w.f107, d.f107);
    d.f107a = text(w.f107a, d.f107a);
    d.ap = text(w.ap, d.ap);
    const ball = env.drag.shape?.cannonball;
    if (ball) {
      d.dragShape = "cannonball";
      d.dragArea = text(ball.area_m2, d.dragArea);
      d.dragCd = text(ball.cd, d.dragCd);
    }
  }
  if (env.srp) {
    const ball = env.srp.shape?.cannonball;
    d.srp = ball ? "cannonball" : "facets";
    if (ball) {
      d.srpArea = text(ball.area_m2, d.srpArea);
      d.srpCr = text(ball.cr, d.srpCr);
    }
    if (SHADOWS.includes(env.srp.shadow)) d.shadow = env.srp.shadow;
  }
  if (env.magnetic) {
    d.magnetic = true;
    d.dipole = vec(env.magnetic.residual_dipole_A_m2, d.dipole);
  }
  const surf = s.spacecraft?.surface ?? {};
  d.surfaceCd = text(surf.cd, d.surfaceCd);
  d.surfaceSpecular = text(surf.specular, d.surfaceSpecular);
  d.surfaceDiffuse = text(surf.diffuse, d.surfaceDiffuse);
  const facets: Json[] = Array.isArray(s.spacecraft?.facets) ? s.spacecraft.facets : [];
  d.panels = facets.map((f) => {
    const p = newPanel();
    return {
      area: text(f.area_m2, p.area),
      normal: vec(f.normal_b, p.normal),
      centre: vec(f.centre_m, p.centre),
      cd: text(f.cd, p.cd),
      specular: text(f.specular, p.specular),
      diffuse: text(f.diffuse, p.diffuse),
    };
  });
  d.update = text(env.update_s, d.update);
  d.forces = s.output?.forces === true;
  return d;
}

/** the same JSON value (key order aside) */
export function sameJson(a: unknown, b: unknown): boolean {
  if (a === b) return true;
  if (Array.isArray(a) || Array.isArray(b)) {
    return Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, k) => sameJson(x, b[k]));
  }
  if (a && b && typeof a === "object" && typeof b === "object") {
    const ka = Object.keys(a);
    return ka.length === Object.keys(b).length && ka.every((k) => sameJson((a as Json)[k], (b as Json)[k]));
  }
  return false;
}

/** set `obj[key]` when the scenario had the key or the value is not the default */
export function put(obj: Json, key: string, value: unknown, dflt: unknown): void {
  if (key in obj || !sameJson(value, dflt)) obj[key] = value;
}

/** an object of the scenario, made only if something goes in it */
export function section(s: Json, key: string, fill: (o: Json) => void): void {
  const o = s[key] && typeof s[key] === "object" ? s[key] : {};
  fill(o);
  if (key in s || Object.keys(o).length > 0) s[key] = o;
}

const vecNum = (v: Vec3Text) => v.map((x) => num(x));

/** write the draft into `s` (a copy of the loaded scenario, edited in place) */
export function applyEnvironment(d: EnvironmentDraft, s: Json): void {
  section(s, "environment", (env) => {
    put(env, "third_bodies", [...(d.sun ? ["sun"] : []), ...(d.moon ? ["moon"] : [])], []);
    let drag: Json = null;
    if (d.drag !== "off") {
      const was = env.drag && typeof env.drag === "object" ? env.drag : {};
      drag = {
        ...was,
        atmosphere: d.drag,
        space_weather: d.weatherFile !== null ? { file: d.weatherFile } : { f107: num(d.f107), f107a: num(d.f107a), ap: num(d.ap) },
        shape: d.dragShape === "cannonball" ? { cannonball: { area_m2: num(d.dragArea), cd: num(d.dragCd) } } : "facets",
      };
    }
    put(env, "drag", drag, null);
    const srp =
      d.srp === "off"
        ? null
        : { shape: d.srp === "cannonball" ? { cannonball: { area_m2: num(d.srpArea), cr: num(d.srpCr) } } : "facets", shadow: d.shadow };
    put(env, "srp", srp, null);
    const magnetic = d.magnetic ? { ...(env.magnetic ?? {}), model: "igrf", residual_dipole_A_m2: vecNum(d.dipole) } : null;
    put(env, "magnetic", magnetic, null);
    // blank: the scenario's automatic interval (null)
    put(env, "update_s", d.update.trim() === "" ? null : num(d.update), null);
  });
  section(s, "spacecraft", (sc) => {
    const surface = { cd: num(d.surfaceCd), specular: num(d.surfaceSpecular), diffuse: num(d.surfaceDiffuse) };
    put(sc, "surface", surface, { cd: 2.2, specular: 0.1, diffuse: 0.2 });
    const facets = d.panels.map((p) => ({
      area_m2: num(p.area),
      normal_b: vecNum(p.normal),
      centre_m: vecNum(p.centre),
      cd: num(p.cd),
      specular: num(p.specular),
      diffuse: num(p.diffuse),
    }));
    put(sc, "facets", facets, []);
  });
  section(s, "output", (o) => put(o, "forces", d.forces, false));
}

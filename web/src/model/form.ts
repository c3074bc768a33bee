// The form's state and its two translations: scenario -> form (a preset, an imported file, a past
// run) and form -> scenario (the body POST /api/runs takes). Pure: no DOM here.
//
// The form edits a scenario rather than replacing it: fields it does not show (epoch, a custom
// inertia, ...) pass through unchanged. Numbers are kept as the text the user typed, so a bad value
// reaches the server as typed and comes back with the server's message for that field.

import type { components } from "../api/types.gen";
import type { Lang } from "../i18n";
import { THRUSTER_IDS } from "./layout";
import { normalizeNumber } from "./numberText";

export type Scenario = components["schemas"]["Scenario"];

export interface Pulse {
  start: string;
  end: string;
}

export interface ThrusterForm {
  on: boolean;
  pulses: Pulse[];
}

/** the ids of the simple fields; each is one control in the page */
export const BASIC_FIELDS = [
  "duration",
  "thrust",
  "altitude",
  "mass",
  "lx",
  "ly",
  "lz",
  "yaw",
  "pitch",
  "roll",
  "position",
] as const;

export const ADVANCED_FIELDS = [
  "name",
  "outputStep",
  "orbitKind",
  "inclination",
  "raan",
  "aKm",
  "ecc",
  "argp",
  "nu",
  "tle1",
  "tle2",
  "rx",
  "ry",
  "rz",
  "vx",
  "vy",
  "vz",
  "reference",
  "rateX",
  "rateY",
  "rateZ",
  "isp",
  "gravity",
  "gravityDegree",
  "gravityOrder",
  "gravityGradient",
  "model",
  "method",
  "rtol",
  "step",
] as const;

export type BasicField = (typeof BASIC_FIELDS)[number];
export type AdvancedField = (typeof ADVANCED_FIELDS)[number];
export type FieldId = BasicField | AdvancedField;

export type FormValues = Record<FieldId, string>;

export interface FormState {
  values: FormValues;
  thrusters: ThrusterForm[];
}

/** Where each field lives in the scenario (for 422 messages and for editing). */
export const FIELD_PATHS: Record<FieldId, string> = {
  duration: "duration_s",
  thrust: "thrusters.thrust_N",
  altitude: "orbit.circular.altitude_km",
  mass: "spacecraft.mass_kg",
  lx: "spacecraft.size_m[0]",
  ly: "spacecraft.size_m[1]",
  lz: "spacecraft.size_m[2]",
  yaw: "attitude.yaw_deg",
  pitch: "attitude.pitch_deg",
  roll: "attitude.roll_deg",
  position: "orbit.circular.arg_latitude_deg",
  name: "name",
  outputStep: "output_step_s",
  orbitKind: "orbit",
  inclination: "orbit.circular.inclination_deg",
  raan: "orbit.circular.raan_deg",
  aKm: "orbit.keplerian.a_km",
  ecc: "orbit.keplerian.e",
  argp: "orbit.keplerian.argp_deg",
  nu: "orbit.keplerian.nu_deg",
  tle1: "orbit.tle[0]",
  tle2: "orbit.tle[1]",
  rx: "orbit.state.r_m[0]",
  ry: "orbit.state.r_m[1]",
  rz: "orbit.state.r_m[2]",
  vx: "orbit.state.v_m_s[0]",
  vy: "orbit.state.v_m_s[1]",
  vz: "orbit.state.v_m_s[2]",
  reference: "attitude.reference",
  rateX: "attitude.rate_rad_s[0]",
  rateY: "attitude.rate_rad_s[1]",
  rateZ: "attitude.rate_rad_s[2]",
  isp: "thrusters.isp_s",
  gravity: "environment.gravity",
  gravityDegree: "environment.gravity.degree",
  gravityOrder: "environment.gravity.order",
  gravityGradient: "environment.gravity_gradient",
  model: "model.attitude",
  method: "integrator.method",
  rtol: "integrator.rtol",
  step: "integrator.step_s",
};

const str = (x: unknown, fallback = ""): string =>
  x === null || x === undefined ? fallback : typeof x === "number" ? String(x) : String(x);

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Json = any;

export function emptyThrusters(): ThrusterForm[] {
  return THRUSTER_IDS.map(() => ({ on: false, pulses: [{ start: "0", end: "0" }] }));
}

export function formFromScenario(sc: Scenario): FormState {
  const s = sc as Json;
  const orbit = s.orbit ?? {};
  const circ = orbit.circular;
  const kep = orbit.keplerian;
  const tle: string[] | null = Array.isArray(orbit.tle) ? orbit.tle : null;
  const state = orbit.state;
  const r = state?.r_m ?? [];
  const vel = state?.v_m_s ?? [];
  const size = s.spacecraft?.size_m ?? [0.1, 0.1, 0.1];
  const rate = s.attitude?.rate_rad_s ?? [0, 0, 0];
  const grav = s.environment?.gravity;
  const values: FormValues = {
    duration: str(s.duration_s, "10"),
    thrust: str(s.thrusters?.thrust_N, "1"),
    altitude: str(circ?.altitude_km ?? (kep ? kep.a_km - 6378.137 : 1000)),
    mass: str(s.spacecraft?.mass_kg, "5"),
    lx: str(size[0]),
    ly: str(size[1]),
    lz: str(size[2]),
    yaw: str(s.attitude?.yaw_deg, "0"),
    pitch: str(s.attitude?.pitch_deg, "0"),
    roll: str(s.attitude?.roll_deg, "0"),
    position: str(circ?.arg_latitude_deg ?? 0),
    name: str(s.name, "untitled"),
    outputStep: str(s.output_step_s, "0.01"),
    orbitKind: tle ? "tle" : state ? "state" : kep ? "keplerian" : "circular",
    inclination: str(circ?.inclination_deg ?? kep?.i_deg ?? 0),
    raan: str(circ?.raan_deg ?? kep?.raan_deg ?? 0),
    aKm: str(kep?.a_km ?? 6378.137 + Number(circ?.altitude_km ?? 1000)),
    ecc: str(kep?.e ?? 0),
    argp: str(kep?.argp_deg ?? 0),
    nu: str(kep?.nu_deg ?? 0),
    tle1: str(tle?.[0], ""),
    tle2: str(tle?.[1], ""),
    rx: str(r[0], ""),
    ry: str(r[1], ""),
    rz: str(r[2], ""),
    vx: str(vel[0], ""),
    vy: str(vel[1], ""),
    vz: str(vel[2], ""),
    reference: str(s.attitude?.reference, "lvlh"),
    rateX: str(rate[0]),
    rateY: str(rate[1]),
    rateZ: str(rate[2]),
    isp: str(s.thrusters?.isp_s, ""),
    gravity: grav && typeof grav === "object" ? ("zonal" in grav ? String(grav.zonal) : "egm2008") : "point_mass",
    gravityDegree: str(grav?.degree, "20"),
    gravityOrder: str(grav?.degree !== undefined ? grav.order : 20, ""),
    gravityGradient: s.environment?.gravity_gradient === false ? "false" : "true",
    model: str(s.model?.attitude, "nonlinear"),
    method: str(s.integrator?.method, "dop853"),
    rtol: str(s.integrator?.rtol, "1e-10"),
    step: str(s.integrator?.step_s, ""),
  };
  const thrusters = emptyThrusters();
  const byThruster = new Map<number, Pulse[]>();
  for (const f of (s.firings ?? []) as Json[]) {
    const list = byThruster.get(f.thruster) ?? [];
    list.push({ start: str(f.start_s), end: str(f.end_s) });
    byThruster.set(f.thruster, list);
  }
  for (const [id, pulses] of byThruster) {
    if (id >= 1 && id <= thrusters.length) {
      pulses.sort((a, b) => Number(a.start) - Number(b.start));
      thrusters[id - 1] = { on: true, pulses };
    }
  }
  return { values, thrusters };
}

/** text -> number when it is one (in the page's language: 0,2 in Spanish); otherwise the text
 * itself, for the server to name */
export function num(text: string, lang?: Lang): number | string {
  const t = normalizeNumber(text, lang);
  if (t === "") return t;
  const x = Number(t);
  return Number.isFinite(x) ? x : text.trim();
}

export interface FiringSource {
  thruster: number;
  pulse: number;
}

export interface Built {
  scenario: Scenario;
  /** firings[k] came from thruster `thruster`, pulse `pulse` (0-based) of the form */
  firings: FiringSource[];
}

export function scenarioFromForm(form: FormState, base: Scenario, lang?: Lang): Built {
  const num = (text: string) => numIn(text, lang);
  const s: Json = structuredClone(base ?? {});
  const v = form.values;
  s.name = v.name.trim() || "untitled";
  s.duration_s = num(v.duration);
  s.output_step_s = num(v.outputStep);
  s.spacecraft = { ...(s.spacecraft ?? {}), mass_kg: num(v.mass), size_m: [num(v.lx), num(v.ly), num(v.lz)] };
  const isp = v.isp.trim();
  if (!s.thrusters?.custom) {
    s.thrusters = { ...(s.thrusters ?? {}), layout: "cube8", thrust_N: num(v.thrust), isp_s: isp === "" ? null : num(isp) };
  }
  let epoch = s.orbit?.epoch;
  if (v.orbitKind === "tle") {
    const lines = [v.tle1.trimEnd(), v.tle2.trimEnd()];
    // A TLE runs from its own epoch unless this very TLE came with one (a past run reopened).
    const same = Array.isArray(s.orbit?.tle) && s.orbit.tle.join("\n") === lines.join("\n");
    if (!same) epoch = undefined;
    s.orbit = { tle: lines };
  } else if (v.orbitKind === "state") {
    s.orbit = { state: { r_m: [num(v.rx), num(v.ry), num(v.rz)], v_m_s: [num(v.vx), num(v.vy), num(v.vz)] } };
  } else if (v.orbitKind === "keplerian") {
    s.orbit = {
      keplerian: {
        a_km: num(v.aKm),
        e: num(v.ecc),
        i_deg: num(v.inclination),
        raan_deg: num(v.raan),
        argp_deg: num(v.argp),
        nu_deg: num(v.nu),
      },
    };
  } else {
    s.orbit = {
      circular: {
        altitude_km: num(v.altitude),
        inclination_deg: num(v.inclination),
        raan_deg: num(v.raan),
        arg_latitude_deg: num(v.position),
      },
    };
  }
  if (epoch !== undefined) s.orbit.epoch = epoch;
  s.attitude = {
    ...(s.attitude ?? {}),
    reference: v.reference || "lvlh",
    yaw_deg: num(v.yaw),
    pitch_deg: num(v.pitch),
    roll_deg: num(v.roll),
    rate_rad_s: [num(v.rateX), num(v.rateY), num(v.rateZ)],
  };
  // a scenario without these keys gets none while they keep their defaults (round-trips unchanged)
  const env = s.environment && typeof s.environment === "object" ? s.environment : {};
  const gravity = v.gravity === "point_mass" || v.gravity === "" ? "point_mass" : v.gravity === "egm2008" ? gravityField(v) : { zonal: Number(v.gravity) };
  if ("gravity" in env || gravity !== "point_mass") env.gravity = gravity;
  if ("gravity_gradient" in env || v.gravityGradient === "false") env.gravity_gradient = v.gravityGradient !== "false";
  if (s.environment || Object.keys(env).length) s.environment = env;
  s.model = { ...(s.model ?? {}), attitude: v.model || "nonlinear" };
  const step = v.step.trim();
  s.integrator = { ...(s.integrator ?? {}), method: v.method || "dop853", rtol: num(v.rtol) };
  if (step !== "") s.integrator.step_s = num(step);
  else delete s.integrator.step_s;
  const firings: Json[] = [];
  const sources: FiringSource[] = [];
  form.thrusters.forEach((th, k) => {
    if (!th.on) return;
    th.pulses.forEach((p, j) => {
      firings.push({ thruster: k + 1, start_s: num(p.start), end_s: num(p.end) });
      sources.push({ thruster: k + 1, pulse: j });
    });
  });
  s.firings = firings;
  return { scenario: s as Scenario, firings: sources };
}

const numIn = num;

/** the EGM2008 field to the form's degree and order (an empty order: the degree) */
function gravityField(v: FormValues): Json {
  const order = v.gravityOrder.trim();
  return { field: "egm2008", degree: num(v.gravityDegree), order: order === "" ? null : num(order) };
}

/** the control a server message belongs to: a field id, a pulse's start/end, a switch, or null */
export type ControlRef =
  | { kind: "field"; id: FieldId }
  | { kind: "pulse"; thruster: number; pulse: number; end: "start" | "end" }
  | { kind: "thruster"; thruster: number };

export function controlForField(path: string, built: Built | null, orbitKind = "circular"): ControlRef | null {
  const f = /^firings\[(\d+)\](?:\.(\w+))?/.exec(path);
  if (f) {
    const src = built?.firings[Number(f[1])];
    if (!src) return null;
    if (f[2] === "start_s") return { kind: "pulse", thruster: src.thruster, pulse: src.pulse, end: "start" };
    if (f[2] === "end_s") return { kind: "pulse", thruster: src.thruster, pulse: src.pulse, end: "end" };
    return { kind: "thruster", thruster: src.thruster };
  }
  if (path === "firings") return { kind: "field", id: "isp" };
  // exact, then the longest field path that prefixes the message's path (size_m -> lx)
  let best: FieldId | null = null;
  let bestLen = -1;
  for (const [id, p] of Object.entries(FIELD_PATHS) as [FieldId, string][]) {
    if (orbitKind === "keplerian" && (id === "inclination" || id === "raan") && p.includes("circular")) {
      const kp = p.replace("circular.inclination_deg", "keplerian.i_deg").replace("circular.raan_deg", "keplerian.raan_deg");
      if (kp === path) return { kind: "field", id };
    }
    if (p === path) return { kind: "field", id };
    const stem = p.replace(/\[\d+\]$/, "");
    if ((path === stem || path.startsWith(stem + ".") || path.startsWith(stem + "[")) && stem.length > bestLen) {
      best = id;
      bestLen = stem.length;
    }
  }
  if (path === "orbit.keplerian") return { kind: "field", id: "ecc" };
  if (path.startsWith("orbit.circular") && bestLen < "orbit.circular".length) return { kind: "field", id: "altitude" };
  return best ? { kind: "field", id: best } : null;
}

// A run's default name, one a user can tell apart in History: the preset it started from, what
// was changed from it, and the time it was started. Pure: the labels come in as arguments.

import { BASIC_FIELDS, type FieldId, type FormState } from "./form";
import { THRUSTER_IDS } from "./layout";

export interface NameParts {
  preset: string;
  /** short names of the fields, e.g. mass -> "m" */
  short: Partial<Record<FieldId, string>>;
  at: Date;
  locale: string;
}

export const SHORT: Partial<Record<FieldId, string>> = {
  duration: "t", thrust: "F", altitude: "h", mass: "m", lx: "Lx", ly: "Ly", lz: "Lz",
  yaw: "yaw", pitch: "pitch", roll: "roll", position: "u", outputStep: "dt", inclination: "i", raan: "RAAN",
  isp: "Isp", gravity: "gravity", model: "model", method: "method", rtol: "rtol", step: "h0",
};

/** a number as a name shows it: at most 6 significant digits (5.000325622037492 -> 5.00033),
 * the text as typed when it is no number */
export function shortNumber(text: string): string {
  const t = text.trim();
  const x = Number(t);
  if (t === "" || !Number.isFinite(x)) return t;
  return String(Number(x.toPrecision(6)));
}

/** what differs between the form and the preset's form, in a few words */
export function changes(form: FormState, preset: FormState, short = SHORT): string[] {
  const out: string[] = [];
  for (const id of [...BASIC_FIELDS, "outputStep", "inclination", "raan", "isp", "gravity", "model", "method", "rtol", "step"] as FieldId[]) {
    const a = form.values[id]?.trim() ?? "";
    const b = preset.values[id]?.trim() ?? "";
    if (a !== b && !(a !== "" && b !== "" && Number(a) === Number(b))) out.push(`${short[id] ?? id}=${shortNumber(a)}`);
  }
  THRUSTER_IDS.forEach((n, k) => {
    const th = form.thrusters[k];
    const was = preset.thrusters[k];
    const key = (t: typeof th, f = (x: string) => x) => (t?.on ? t.pulses.map((p) => `${f(p.start)}–${f(p.end)}`).join(",") : "");
    if (key(th) !== key(was)) out.push(th?.on ? `Th${n} ${key(th, shortNumber)} s` : `Th${n} off`);
  });
  return out;
}

export function defaultRunName(form: FormState, preset: FormState, parts: NameParts): string {
  const time = parts.at.toLocaleTimeString(parts.locale, { hour: "2-digit", minute: "2-digit", second: "2-digit" });
  const diff = changes(form, preset, parts.short);
  const shown = diff.length > 3 ? [...diff.slice(0, 3), `+${diff.length - 3}`] : diff;
  return [parts.preset, ...(shown.length ? [shown.join(", ")] : []), time].join(" · ").slice(0, 200);
}

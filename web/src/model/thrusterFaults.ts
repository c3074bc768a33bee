// How a scenario's real thrusters differ from the table (thrusters.errors) and which valves are
// stuck (thrusters.failures), in words for each thruster's card: a campaign's sample opened as a
// run carries its draws, and the form shows them (read-only: they travel with the scenario).

import { type Lang, t } from "../i18n";
import { fmt, localeOf } from "./format";

export interface ThrusterError {
  thruster: number;
  thrust_pct?: number;
  misalignment_deg?: number;
  azimuth_deg?: number;
}

export interface Failure {
  thruster: number;
  stuck: "off" | "on";
  at_s?: number;
}

const signed = (x: number, digits: number, locale: string) => (x > 0 ? "+" : "") + fmt(x, digits, locale);

/** thruster number -> its lines ("thrust +13.4 %, misaligned 0.34° toward 197°", "stuck off from 3 s") */
export function faultLines(thrusters: { errors?: ThrusterError[] | null; failures?: Failure[] | null } | null | undefined, lang: Lang): Map<number, string[]> {
  const out = new Map<number, string[]>();
  const locale = localeOf(lang);
  const add = (n: number, text: string) => out.set(n, [...(out.get(n) ?? []), text]);
  for (const e of thrusters?.errors ?? []) {
    const parts: string[] = [];
    if (e.thrust_pct) parts.push(t("faultThrust", { pct: signed(e.thrust_pct, 1, locale) }, lang));
    if (e.misalignment_deg) parts.push(t("faultMisaligned", { deg: fmt(e.misalignment_deg, 2, locale), az: fmt(e.azimuth_deg ?? 0, 0, locale) }, lang));
    if (parts.length) add(e.thruster, parts.join(", "));
  }
  for (const f of thrusters?.failures ?? []) add(f.thruster, t(f.stuck === "on" ? "faultStuckOn" : "faultStuckOff", { at: fmt(f.at_s ?? 0, 3, locale).replace(/[.,]?0+$/, "") || "0" }, lang));
  return out;
}

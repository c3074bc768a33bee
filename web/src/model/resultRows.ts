// The rows of the results table: each quantity from the propagated state (summary.json) and, where
// there is one, the analytic post-impulse estimate beside it (docs/models.md). Pure: the table
// itself is ui/results.ts.

import type { Key } from "../i18n";
import { fmt, fmtSci } from "./format";

// summary.json's shape is docs/scenario.md's
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type Summary = Record<string, any>;

export interface Row {
  key: string;
  label: Key;
  sim: (s: Summary, a0: number, locale: string) => string;
  analytic?: (s: Summary, a0: number, locale: string) => string;
  /** Shown only when this holds (e.g. mean elements exist only with zonal harmonics). */
  when?: (s: Summary) => boolean;
}

const finite = (x: unknown): x is number => typeof x === "number" && Number.isFinite(x);

/** The run's two Δv (docs/scenario.md, the summary): `net`, |∫ F_eci / m dt|, what moved the orbit
 * (the one the impulse estimate is about); `gross`, Σ over thrusters of ∫ |F_k| / m dt, what the
 * thrusters spent. A summary written before `delta_v_gross_m_s` existed has the gross one as
 * `delta_v_m_s` and the net one only as the vector `delta_v_eci_m_s`. */
export function deltaVs(s: Summary): { net: number | null; gross: number | null } {
  const vector = s.delta_v_eci_m_s;
  const norm = Array.isArray(vector) && vector.length === 3 && vector.every(finite) ? Math.hypot(...(vector as number[])) : null;
  if (finite(s.delta_v_gross_m_s)) return { net: finite(s.delta_v_m_s) ? s.delta_v_m_s : norm, gross: s.delta_v_gross_m_s };
  return { net: norm, gross: finite(s.delta_v_m_s) ? s.delta_v_m_s : null };
}

const km = (m: number | null | undefined, d: number, locale: string) => fmt(m === null || m === undefined ? m : m / 1000, d, locale);

export const RESULT_ROWS: Row[] = [
  { key: "speed", label: "rSpeed", sim: (s, _, l) => fmt(s.final?.speed_m_s, 4, l), analytic: (s, _, l) => fmt(s.analytic?.vf_m_s, 4, l) },
  { key: "a", label: "rA", sim: (s, _, l) => km(s.final?.a_m, 4, l), analytic: (s, _, l) => km(s.analytic?.a_m, 4, l) },
  { key: "da", label: "rDa", sim: (s, a0, l) => fmt(s.final?.a_m - a0, 3, l), analytic: (s, _, l) => fmt(s.analytic?.delta_a_m, 3, l) },
  // With J2 the osculating a swings by kilometres twice a revolution: the mean change is the
  // one to set beside the impulse estimate (docs/models.md, "Mean elements"); null when the mean
  // theory cannot resolve it.
  {
    key: "da-mean",
    label: "rDaMean",
    sim: (s, _, l) => fmt(s.mean?.delta_a_m, 3, l),
    analytic: (s, _, l) => fmt(s.analytic?.delta_a_m, 3, l),
    when: (s) => Boolean(s.mean) && finite(s.mean.delta_a_m),
  },
  { key: "apogee", label: "rApogee", sim: (s, _, l) => km(s.final?.apogee_altitude_m, 4, l), analytic: (s, _, l) => km(s.analytic?.apogee_altitude_m, 4, l) },
  { key: "perigee", label: "rPerigee", sim: (s, _, l) => km(s.final?.perigee_altitude_m, 4, l), analytic: (s, _, l) => km(s.analytic?.perigee_altitude_m, 4, l) },
  { key: "e", label: "rE", sim: (s, _, l) => fmtSci(s.final?.e, 3, l), analytic: (s, _, l) => fmtSci(s.analytic?.e, 3, l) },
  { key: "period", label: "rPeriod", sim: (s, _, l) => fmt(s.final?.period_s, 3, l), analytic: (s, _, l) => fmt(s.analytic?.period_s, 3, l) },
  { key: "i", label: "rI", sim: (s, _, l) => fmt(s.final?.i_deg, 4, l) },
  // the net Δv is what the impulse estimate is about; the gross one has no estimate beside it
  { key: "dv", label: "rDv", sim: (s, _, l) => fmt(deltaVs(s).net, 5, l), analytic: (s, _, l) => fmt(s.analytic?.dv_m_s, 5, l) },
  { key: "dv-gross", label: "rDvGross", sim: (s, _, l) => fmt(deltaVs(s).gross, 5, l), when: (s) => deltaVs(s).gross !== null },
  { key: "prop", label: "rProp", sim: (s, _, l) => fmtSci(s.propellant_kg ?? 0, 3, l) },
  { key: "roll", label: "rRoll", sim: (s, _, l) => fmt(s.final?.roll_deg, 3, l) },
  { key: "pitch", label: "rPitch", sim: (s, _, l) => fmt(s.final?.pitch_deg, 3, l) },
  { key: "yaw", label: "rYaw", sim: (s, _, l) => fmt(s.final?.yaw_deg, 3, l) },
];

// A run's time series as the API returns it (format=json: one array per column), and what the
// views ask of it: the row at a time, the orientation between rows, differences of two runs.

import { type Quat, type Vec3, qLvlhFromBody, slerp } from "./attitude";

export interface Series {
  columns: string[];
  rows: number;
  data: Record<string, (number | null)[]>;
}

export function col(s: Series, name: string): number[] {
  const c = s.data[name];
  if (!c) throw new Error(`the time series has no column ${name}`);
  return c as number[];
}

/** index i with t[i] <= t < t[i+1] (clamped), and the fraction of the way to i+1 */
export function locate(times: number[], t: number): { i: number; f: number } {
  const n = times.length;
  if (n === 0) return { i: 0, f: 0 };
  if (t <= times[0]) return { i: 0, f: 0 };
  if (t >= times[n - 1]) return { i: n - 1, f: 0 };
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return { i: lo, f: span > 0 ? (t - times[lo]) / span : 0 };
}

export function stateAt(s: Series, i: number): { r: Vec3; v: Vec3; q: Quat } {
  const g = (c: string) => col(s, c)[i];
  return {
    r: [g("x_m"), g("y_m"), g("z_m")],
    v: [g("vx_m_s"), g("vy_m_s"), g("vz_m_s")],
    q: [g("qw"), g("qx"), g("qy"), g("qz")],
  };
}

/** orientation of the body relative to LVLH at row i */
export function bodyInLvlhAt(s: Series, i: number): Quat {
  const { r, v, q } = stateAt(s, i);
  return qLvlhFromBody(r, v, q);
}

/** orientation of the body relative to LVLH at time t, interpolated between rows */
export function bodyInLvlh(s: Series, t: number): Quat {
  const times = col(s, "t_s");
  const { i, f } = locate(times, t);
  const a = bodyInLvlhAt(s, i);
  if (f === 0 || i + 1 >= times.length) return a;
  return slerp(a, bodyInLvlhAt(s, i + 1), f);
}

/** the `thrusters_on` mask in force at time t (a firing holds from its row to the next) */
export function maskAt(s: Series, t: number): number {
  const times = col(s, "t_s");
  const { i } = locate(times, t);
  return col(s, "thrusters_on")[i] ?? 0;
}

export const wrapDeg = (x: number) => ((((x + 180) % 360) + 360) % 360) - 180;

export interface Differences {
  t_s: number[];
  [name: string]: number[];
}

/** The 3-2-1 angles with pitch in [-90°, 90°]: (roll, pitch, yaw) and (roll + 180°, ±180° −
 * pitch, yaw + 180°) are one attitude, and the thesis's linear model integrates its angles past
 * ±90° of pitch where the coupled model's, read from its quaternion, never go. Angles of two runs
 * are compared in this one form, or a Δpitch of 20° reads as 200°. */
export function canonicalEuler(roll: number, pitch: number, yaw: number): [number, number, number] {
  const p = wrapDeg(pitch);
  if (Math.abs(p) <= 90) return [wrapDeg(roll), p, wrapDeg(yaw)];
  return [wrapDeg(roll + 180), (p > 0 ? 180 : -180) - p, wrapDeg(yaw + 180)];
}

/** the angle (deg) of the rotation between two unit quaternions [w, x, y, z] */
export function rotationBetweenDeg(a: number[], b: number[]): number {
  const na = Math.hypot(...a);
  const nb = Math.hypot(...b);
  const dot = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]) / (na * nb);
  return (2 * Math.acos(Math.min(1, dot)) * 180) / Math.PI;
}

/** other − reference, column by column, on the reference's times: angles in the one 3-2-1 form
 * (canonicalEuler) and wrapped to ±180°, with a gap (null, no vertical line drawn) where a
 * difference crosses ±180°; `attitude_deg`, the angle of the rotation from one run's attitude to
 * the other's (when both have their quaternions), the difference that does not depend on how
 * the angles are written; rates in deg/s. The two runs of a comparison share their output times. */
export function differences(reference: Series, other: Series): Differences {
  const t = col(reference, "t_s");
  const tOther = col(other, "t_s");
  const at = (s: Series, times: number[], name: string) => {
    const y = col(s, name);
    return t.map((ti) => {
      const { i, f } = locate(times, ti);
      return f === 0 || i + 1 >= y.length ? y[i] : y[i] + f * (y[i + 1] - y[i]);
    });
  };
  const out: Differences = { t_s: t.slice() };
  const names = ["roll_deg", "pitch_deg", "yaw_deg"];
  const ra = names.map((c) => col(reference, c));
  const rb = names.map((c) => at(other, tOther, c));
  const diffs: number[][] = [[], [], []];
  for (let k = 0; k < t.length; k++) {
    const ea = canonicalEuler(ra[0][k], ra[1][k], ra[2][k]);
    const eb = canonicalEuler(rb[0][k], rb[1][k], rb[2][k]);
    for (let j = 0; j < 3; j++) diffs[j].push(wrapDeg(eb[j] - ea[j]));
  }
  names.forEach((c, j) => (out[c] = breakAtWraps(diffs[j])));
  const quat = ["qw", "qx", "qy", "qz"];
  if (quat.every((c) => reference.data[c] && other.data[c])) {
    const qa = quat.map((c) => col(reference, c));
    const qb = quat.map((c) => at(other, tOther, c));
    out.attitude_deg = t.map((_, k) => rotationBetweenDeg(qa.map((q) => q[k]), qb.map((q) => q[k])));
  }
  for (const c of ["wx_rad_s", "wy_rad_s", "wz_rad_s"]) {
    const a = col(reference, c);
    const b = at(other, tOther, c);
    out[c.replace("_rad_s", "_deg_s")] = a.map((ai, k) => ((b[k] - ai) * 180) / Math.PI);
  }
  for (const c of ["radius_m", "speed_m_s", "a_m"]) {
    const a = col(reference, c);
    const b = at(other, tOther, c);
    out[c] = a.map((ai, k) => b[k] - ai);
  }
  return out;
}

/** a wrapped angle's series with null at the row where it jumps across ±180° (the same length:
 * one row is not drawn, and neither is the vertical line) */
function breakAtWraps(y: number[]): number[] {
  return y.map((v, k) => (k > 0 && Math.abs(v - y[k - 1]) > 180 ? null : v)) as number[];
}

export function maxAbs(values: number[]): number {
  let m = 0;
  for (const v of values) if (Number.isFinite(v) && Math.abs(v) > m) m = Math.abs(v);
  return m;
}

/** two traces draw as one curve (the same shape once each is scaled to its own range, as
 * autoranged axes do): say so, or one hides under the other */
export function sameShape(a: number[], b: number[], tol = 1e-3): boolean {
  if (a.length !== b.length || a.length === 0) return false;
  const norm = (y: number[]) => {
    let lo = Infinity;
    let hi = -Infinity;
    for (const v of y) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    const span = hi - lo;
    return { lo, span };
  };
  const na = norm(a);
  const nb = norm(b);
  // two flat lines coincide only when they are the same value
  if (na.span === 0 || nb.span === 0) return na.span === nb.span && Math.abs(na.lo - nb.lo) <= tol * Math.max(1, Math.abs(na.lo));
  for (let k = 0; k < a.length; k++) {
    if (Math.abs((a[k] - na.lo) / na.span - (b[k] - nb.lo) / nb.span) > tol) return false;
  }
  return true;
}

/** the smallest difference of two runs that is more than floating-point round-off: a relative
 * 1e-12 of the quantity's size (ten thousand ulps) */
export function numericalFloor(values: number[]): number {
  return 1e-12 * maxAbs(values);
}

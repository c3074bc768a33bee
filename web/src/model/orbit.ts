// Conic sections for the orbit view: the osculating orbit through a state, as a polyline.

import { type Vec3, cross } from "./attitude";

export const MU_EARTH = 3.986004418e14;
export const R_EARTH = 6378137.0;

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: Vec3) => Math.hypot(a[0], a[1], a[2]);
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];

export interface Conic {
  /** semi-latus rectum, m */
  p: number;
  e: number;
  /** semi-major axis, m (negative for a hyperbola, Infinity for a parabola) */
  a: number;
  /** unit vectors of the perifocal frame in ECI: P toward periapsis, Q 90° ahead, W normal */
  P: Vec3;
  Q: Vec3;
  W: Vec3;
}

export function conicFromState(r: Vec3, v: Vec3, mu = MU_EARTH): Conic {
  const h = cross(r, v);
  const hn = norm(h);
  const rn = norm(r);
  const eVec = sub(scale(cross(v, h), 1 / mu), scale(r, 1 / rn));
  const e = norm(eVec);
  const W = scale(h, 1 / hn);
  // near-circular: measure from the current position, the periapsis is not defined
  const P = e > 1e-9 ? scale(eVec, 1 / e) : scale(r, 1 / rn);
  const Q = cross(W, P);
  const energy = dot(v, v) / 2 - mu / rn;
  const a = Math.abs(energy) < 1e-12 ? Infinity : -mu / (2 * energy);
  return { p: (hn * hn) / mu, e, a, P, Q, W };
}

/** points of the conic in ECI, m; an open conic is drawn out to `maxRadius` */
export function conicPoints(c: Conic, n = 256, maxRadius = 10 * R_EARTH): Vec3[] {
  let nuMax = Math.PI;
  if (c.e >= 1) {
    // r = p / (1 + e cos ν) reaches maxRadius at cos ν = (p / maxRadius − 1) / e
    const cosNu = Math.max(-1, Math.min(1, (c.p / maxRadius - 1) / c.e));
    nuMax = Math.min(Math.acos(cosNu), Math.acos(-1 / c.e) - 1e-6);
  }
  const pts: Vec3[] = [];
  for (let k = 0; k <= n; k++) pts.push(conicPoint(c, -nuMax + (2 * nuMax * k) / n));
  return pts;
}

/** perigee and apogee heights above the equatorial radius, km (apogee Infinity when open) */
export function heightsKm(c: Conic): { perigee_km: number; apogee_km: number } {
  const rp = c.p / (1 + c.e);
  const ra = c.e < 1 ? c.p / (1 - c.e) : Infinity;
  return { perigee_km: (rp - R_EARTH) / 1e3, apogee_km: (ra - R_EARTH) / 1e3 };
}

/** the point of the conic at true anomaly ν (rad), ECI, m */
export function conicPoint(c: Conic, nu: number): Vec3 {
  const radius = c.p / (1 + c.e * Math.cos(nu));
  const x = radius * Math.cos(nu);
  const y = radius * Math.sin(nu);
  return [c.P[0] * x + c.Q[0] * y, c.P[1] * x + c.Q[1] * y, c.P[2] * x + c.Q[2] * y];
}

// The Sun's direction in the inertial frame, to light the orbit view's Earth: the low-precision
// series of Montenbruck & Gill, Satellite Orbits (2000), section 3.3.2, as the core uses it
// (crates/impulso-core/src/environment/sun.rs), good to an arcminute: far finer than a lit
// hemisphere shows. TT is taken as UTC + 69.184 s (the leap seconds of 2017 on).

import type { Vec3 } from "./attitude";
import { julianDate } from "./sidereal";

const J2000_JD = 2451545.0;
const TT_MINUS_UTC_DAYS = 69.184 / 86400;
const OBLIQUITY = (23.43929111 * Math.PI) / 180;
const ARCSEC = Math.PI / (180 * 3600);

/** the unit vector from the Earth to the Sun, inertial axes, at the instant `ms` (since 1970, UTC) */
export function sunDirection(ms: number): Vec3 {
  const t = (julianDate(ms) + TT_MINUS_UTC_DAYS - J2000_JD) / 36525;
  const m = ((357.5256 + 35999.049 * t) * Math.PI) / 180;
  // the longitude of perihelion in the J2000 frame advances 0.3225° a century
  const lambda = ((282.94 + 0.3225 * t) * Math.PI) / 180 + m + 6892 * ARCSEC * Math.sin(m) + 72 * ARCSEC * Math.sin(2 * m);
  const [s, c] = [Math.sin(lambda), Math.cos(lambda)];
  return [c, s * Math.cos(OBLIQUITY), s * Math.sin(OBLIQUITY)];
}

/** the Sun's direction `t_s` seconds after an ISO 8601 epoch (no offset means UTC) */
export function sunDirectionAt(epoch: string, t_s: number): Vec3 {
  const iso = /[zZ]|[+-]\d\d:?\d\d$/.test(epoch) ? epoch : `${epoch}Z`;
  return sunDirection(Date.parse(iso) + t_s * 1000);
}

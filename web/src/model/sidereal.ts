// Greenwich mean sidereal time: the Earth's rotation angle about ECI z, which turns the textured
// Earth of the orbit view so that the ground under the orbit is right. IAU 1982 (Vallado,
// Fundamentals of Astrodynamics and Applications, 4th ed., eq. 3-47), with UTC for UT1: the two
// differ by less than 0.9 s, 0.004° of rotation, below what the view shows.

const DAY_MS = 86400000;
const J2000_JD = 2451545.0;
const UNIX_EPOCH_JD = 2440587.5;

/** the Julian date of an instant */
export const julianDate = (ms: number): number => ms / DAY_MS + UNIX_EPOCH_JD;

/** GMST in degrees, 0 ≤ θ < 360, at the instant `ms` (milliseconds since 1970, UT1 ≈ UTC) */
export function gmstDeg(ms: number): number {
  const T = (julianDate(ms) - J2000_JD) / 36525;
  const seconds = 67310.54841 + (876600 * 3600 + 8640184.812866) * T + 0.093104 * T * T - 6.2e-6 * T * T * T;
  const deg = (seconds / 240) % 360; // 86400 s of sidereal time make 360°
  return deg < 0 ? deg + 360 : deg;
}

/** GMST at `t_s` seconds after an ISO 8601 epoch (no offset means UTC, as in the scenario) */
export function gmstAtDeg(epoch: string, t_s: number): number {
  const iso = /[zZ]|[+-]\d\d:?\d\d$/.test(epoch) ? epoch : `${epoch}Z`;
  return gmstDeg(Date.parse(iso) + t_s * 1000);
}

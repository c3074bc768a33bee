// The Campaign page's words for the samples' columns: a figure (attitude_error_deg, a_m) or a
// varied value (thrusters.thrust_N[1], firings[0].start_s) as a person reads it, in the page's
// language and in the unit it is shown in (a_m in km), and a sample's status. A column this file
// does not know shows its own name.

import type { Lang } from "../i18n";

export interface ColumnLabel {
  label: string;
  /** shown values are the column's times this (a_m in km: 1e-3) */
  scale: number;
}

type Words = [en: string, es: string, scale?: number];

const FIGURES: Record<string, Words> = {
  attitude_error_deg: ["Attitude error (deg)", "Error de actitud (grados)"],
  rate_rad_s: ["Final rate (rad/s)", "Velocidad angular final (rad/s)"],
  wx_rad_s: ["Final rate x (rad/s)", "Velocidad angular final x (rad/s)"],
  wy_rad_s: ["Final rate y (rad/s)", "Velocidad angular final y (rad/s)"],
  wz_rad_s: ["Final rate z (rad/s)", "Velocidad angular final z (rad/s)"],
  roll_deg: ["Final roll (deg)", "Roll final (grados)"],
  pitch_deg: ["Final pitch (deg)", "Pitch final (grados)"],
  yaw_deg: ["Final yaw (deg)", "Yaw final (grados)"],
  delta_v_m_s: ["Δv, net (m/s)", "Δv neto (m/s)"],
  delta_v_gross_m_s: ["Δv spent by the thrusters (m/s)", "Δv gastado por los propulsores (m/s)"],
  impulse_N_s: ["Impulse (N·s)", "Impulso (N·s)"],
  propellant_kg: ["Propellant (kg)", "Combustible (kg)"],
  mass_kg: ["Final mass (kg)", "Masa final (kg)"],
  a_m: ["Semi-major axis (km)", "Semieje mayor (km)", 1e-3],
  e: ["Eccentricity", "Excentricidad"],
  i_deg: ["Inclination (deg)", "Inclinación (grados)"],
  apogee_altitude_m: ["Apogee height (km)", "Altura del apogeo (km)", 1e-3],
  perigee_altitude_m: ["Perigee height (km)", "Altura del perigeo (km)", 1e-3],
  altitude_m: ["Final altitude (km)", "Altitud final (km)", 1e-3],
  speed_m_s: ["Final speed (m/s)", "Velocidad final (m/s)"],
  pulses: ["Control pulses", "Pulsos de control"],
  on_time_s: ["Valve-open time (s)", "Tiempo de válvula abierta (s)"],
  last_attitude_error_deg: ["Final attitude error of the control (deg)", "Error de actitud final del control (grados)"],
};

const AXES = ["x", "y", "z"];

/** the varied paths impulso's dispersions realise (docs/campaigns.md), by pattern */
const VARIED: [RegExp, (m: RegExpExecArray) => Words][] = [
  [/^thrusters\.thrust_N\[(\d+)\]$/, (m) => [`Thrust of Th${m[1]} (N)`, `Empuje del Th${m[1]} (N)`]],
  [/^thrusters\.thrust_N$/, () => ["Thrust (N)", "Empuje (N)"]],
  [/^thrusters\.misalignment_deg\[(\d+)\]$/, (m) => [`Misalignment of Th${m[1]} (deg)`, `Desalineación del Th${m[1]} (grados)`]],
  [/^thrusters\.azimuth_deg\[(\d+)\]$/, (m) => [`Misalignment azimuth of Th${m[1]} (deg)`, `Acimut de la desalineación del Th${m[1]} (grados)`]],
  [/^firings\[(\d+)\]\.start_s$/, (m) => [`Firing ${Number(m[1]) + 1} start (s)`, `Inicio del encendido ${Number(m[1]) + 1} (s)`]],
  [/^firings\[(\d+)\]\.end_s$/, (m) => [`Firing ${Number(m[1]) + 1} end (s)`, `Fin del encendido ${Number(m[1]) + 1} (s)`]],
  [/^attitude\.rate_rad_s\[(\d)\]$/, (m) => [`Initial rate ${AXES[Number(m[1])]} (rad/s)`, `Velocidad angular inicial ${AXES[Number(m[1])]} (rad/s)`]],
  [/^attitude\.(yaw|pitch|roll)_deg$/, (m) => [`Initial ${m[1]} (deg)`, `${m[1][0].toUpperCase()}${m[1].slice(1)} inicial (grados)`]],
  [/^spacecraft\.mass_kg$/, () => ["Mass (kg)", "Masa (kg)"]],
  [/^duration_s$/, () => ["Duration (s)", "Tiempo (s)"]],
  [/^orbit\.circular\.altitude_km$/, () => ["Altitude (km)", "Altitud (km)"]],
];

export function columnLabel(name: string, lang: Lang): ColumnLabel {
  const pick = (w: Words): ColumnLabel => ({ label: lang === "es" ? w[1] : w[0], scale: w[2] ?? 1 });
  if (FIGURES[name]) return pick(FIGURES[name]);
  for (const [re, words] of VARIED) {
    const m = re.exec(name);
    if (m) return pick(words(m));
  }
  return { label: name, scale: 1 };
}

const STATUS: Record<string, Words> = {
  ok: ["ok", "válida"],
  invalid: ["invalid", "inválida"],
  failed: ["failed", "fallida"],
};

export function statusLabel(status: string, lang: Lang): string {
  const w = STATUS[status];
  return w ? (lang === "es" ? w[1] : w[0]) : status;
}

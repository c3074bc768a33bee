// The real environment's columns of a run (docs/environment.md), each plot only when its
// columns are there: the atmospheric density (log scale), the magnetic field's strength |B|
// (nT), and with `output.forces` the size of each force's acceleration (log scale).

import { type Series, col } from "../model/timeseries";
import { eclipseBands } from "../model/eclipse";
import { COLORS, draw, layout, line, loadPlotly } from "./plots";
import { t } from "../i18n";

export const B_COLUMNS = ["b_x_T", "b_y_T", "b_z_T"];

export const hasDensity = (s: Series): boolean => s.columns.includes("density_kg_m3");
export const hasField = (s: Series): boolean => B_COLUMNS.every((c) => s.columns.includes(c));

/** the forces with an acceleration triple `acc_<force>_{x,y,z}_m_s2`, in the columns' order */
export function forceNames(s: Series): string[] {
  const out: string[] = [];
  for (const c of s.columns) {
    const m = /^acc_(\w+)_x_m_s2$/.exec(c);
    if (m && s.columns.includes(`acc_${m[1]}_y_m_s2`) && s.columns.includes(`acc_${m[1]}_z_m_s2`)) out.push(m[1]);
  }
  return out;
}

/** |(x, y, z)| row by row, scaled */
export function norm3(x: number[], y: number[], z: number[], scale = 1): number[] {
  return x.map((xi, k) => scale * Math.hypot(xi, y[k], z[k]));
}

export interface EnvironmentHosts {
  density: HTMLElement;
  field: HTMLElement;
  forces: HTMLElement;
}

export async function plotEnvironment(hosts: EnvironmentHosts, s: Series): Promise<void> {
  const P = await loadPlotly();
  const time = col(s, "t_s");
  const shapes = eclipseBands(s);
  const logAxis = (key: "axisDensity" | "axisAccel") => ({ title: { text: t(key), standoff: 8 }, type: "log", gridcolor: "#2a3142", exponentformat: "power", automargin: true });
  const jobs: Promise<void>[] = [];
  if (hasDensity(s)) {
    jobs.push(draw(P, hosts.density, [line(time, col(s, "density_kg_m3"), "ρ", COLORS[3])], layout("plotDensity", "axisDensity", { showlegend: false, shapes, yaxis: logAxis("axisDensity") })));
  }
  if (hasField(s)) {
    const b = norm3(col(s, "b_x_T"), col(s, "b_y_T"), col(s, "b_z_T"), 1e9);
    jobs.push(draw(P, hosts.field, [line(time, b, "|B|", COLORS[4])], layout("plotField", "axisField", { showlegend: false, shapes })));
  }
  const forces = forceNames(s);
  if (forces.length) {
    const traces = forces.map((f, k) => line(time, norm3(col(s, `acc_${f}_x_m_s2`), col(s, `acc_${f}_y_m_s2`), col(s, `acc_${f}_z_m_s2`)), f, COLORS[k % COLORS.length], {}, k));
    jobs.push(draw(P, hosts.forces, traces, layout("plotForces", "axisAccel", { shapes, yaxis: logAxis("axisAccel") })));
  }
  await Promise.all(jobs);
}

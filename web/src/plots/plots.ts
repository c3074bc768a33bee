// Plots against time (Plotly, loaded on first use): speed, radius and altitude, roll/pitch/yaw,
// body rates, the thruster timeline; and the difference plots of a model comparison.
// Plotly brings zoom, hover and export (the camera icon) with it.

import { type Key, t } from "../i18n";
import type { Differences, Series } from "../model/timeseries";
import { col } from "../model/timeseries";
import { THRUSTER_IDS } from "../model/layout";

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Plotly = any;
let plotly: Promise<Plotly> | null = null;

export function loadPlotly(): Promise<Plotly> {
  plotly ??= import("plotly.js-basic-dist-min").then((m) => m.default ?? m);
  return plotly;
}

const COLORS = ["#e5484d", "#30a46c", "#3e63dd", "#f5a524", "#8e4ec6", "#12a594", "#d6409f", "#6e56cf"];

function layout(titleKey: Key, yKey: Key, extra: Record<string, unknown> = {}) {
  return {
    title: { text: t(titleKey), font: { size: 14 }, x: 0.02 },
    margin: { l: 62, r: 16, t: 36, b: 40 },
    height: 260,
    autosize: true,
    paper_bgcolor: "rgba(0,0,0,0)",
    plot_bgcolor: "rgba(0,0,0,0)",
    font: { color: "#d8dde8", size: 11 },
    xaxis: { title: { text: t("axisTime") }, gridcolor: "#2a3142", zerolinecolor: "#3a4356" },
    yaxis: { title: { text: t(yKey) }, gridcolor: "#2a3142", zerolinecolor: "#3a4356", exponentformat: "power" },
    legend: { orientation: "h", y: 1.12, x: 1, xanchor: "right" },
    hovermode: "x unified",
    ...extra,
  };
}

const CONFIG = { responsive: true, displaylogo: false, toImageButtonOptions: { format: "png", scale: 2 } };

function line(x: number[], y: number[], name: string, color: string, extra: Record<string, unknown> = {}) {
  return { x, y, name, type: "scatter", mode: "lines", line: { color, width: 1.8 }, ...extra };
}

export interface PlotHosts {
  speed: HTMLElement;
  radius: HTMLElement;
  angles: HTMLElement;
  rates: HTMLElement;
  thrusters: HTMLElement;
}

export async function plotRun(hosts: PlotHosts, s: Series): Promise<void> {
  const P = await loadPlotly();
  const time = col(s, "t_s");
  const deg = (c: string) => col(s, c).map((v) => (v * 180) / Math.PI);
  const km = (c: string) => col(s, c).map((v) => v / 1000);
  const r = col(s, "radius_m");
  const dr = r.map((v) => v - r[0]);
  const jobs = [
    P.react(hosts.speed, [line(time, col(s, "speed_m_s"), "|v|", COLORS[2])], layout("plotSpeed", "axisSpeed", { showlegend: false }), CONFIG),
    P.react(
      hosts.radius,
      [
        line(time, dr, "Δr", COLORS[3], {
          customdata: km("radius_m"),
          hovertemplate: `Δr %{y:.4f} m · r %{customdata:.6f} km<extra></extra>`,
        }),
        line(time, km("altitude_m"), t("altitudeWord"), COLORS[5], { yaxis: "y2", hovertemplate: `%{y:.6f} km<extra></extra>` }),
      ],
      layout("plotRadius", "axisRadius", {
        yaxis: { title: { text: t("axisRadius") }, gridcolor: "#2a3142", zerolinecolor: "#3a4356" },
        yaxis2: { title: { text: t("axisAltitude") }, overlaying: "y", side: "right", showgrid: false, tickformat: ".4f" },
        margin: { l: 62, r: 78, t: 36, b: 40 },
      }),
      CONFIG,
    ),
    P.react(
      hosts.angles,
      [
        line(time, col(s, "roll_deg"), "roll", COLORS[0]),
        line(time, col(s, "pitch_deg"), "pitch", COLORS[1]),
        line(time, col(s, "yaw_deg"), "yaw", COLORS[2]),
      ],
      layout("plotAngles", "axisAngle"),
      CONFIG,
    ),
    P.react(
      hosts.rates,
      [line(time, deg("wx_rad_s"), "ωx", COLORS[0]), line(time, deg("wy_rad_s"), "ωy", COLORS[1]), line(time, deg("wz_rad_s"), "ωz", COLORS[2])],
      layout("plotRates", "axisRate"),
      CONFIG,
    ),
    P.react(hosts.thrusters, thrusterTraces(time, col(s, "thrusters_on")), thrusterLayout(), CONFIG),
  ];
  await Promise.all(jobs);
}

/** the plots before any run (thesis: "Resetear" returns the graphs to this state); drawing them
 * early also makes the first results draw as fast as the later ones */
export async function plotEmpty(hosts: PlotHosts, duration = 10): Promise<void> {
  const P = await loadPlotly();
  const empty = (titleKey: Key, yKey: Key, extra: Record<string, unknown> = {}) => {
    const l = layout(titleKey, yKey, { showlegend: false, ...extra }) as Record<string, unknown> & { xaxis: object; yaxis: object };
    l.xaxis = { ...l.xaxis, range: [0, duration] };
    l.yaxis = { ...l.yaxis, range: [-1, 1], showticklabels: false };
    return l;
  };
  const th = thrusterLayout() as Record<string, unknown> & { xaxis: object };
  th.xaxis = { ...th.xaxis, range: [0, duration] };
  await Promise.all([
    P.react(hosts.speed, [], empty("plotSpeed", "axisSpeed"), CONFIG),
    P.react(hosts.radius, [], empty("plotRadius", "axisRadius"), CONFIG),
    P.react(hosts.angles, [], empty("plotAngles", "axisAngle"), CONFIG),
    P.react(hosts.rates, [], empty("plotRates", "axisRate"), CONFIG),
    P.react(hosts.thrusters, [], th, CONFIG),
  ]);
}

export async function compareEmpty(hosts: CompareHosts): Promise<void> {
  const P = await loadPlotly();
  await Promise.all([
    P.react(hosts.angles, [], layout("compareAngles", "axisAngle"), CONFIG),
    P.react(hosts.rates, [], layout("compareRates", "axisRate"), CONFIG),
    P.react(hosts.orbit, [], layout("compareOrbit", "axisRadius"), CONFIG),
  ]);
}

/** one step trace per thruster: at height n while thruster n fires */
export function thrusterTraces(time: number[], mask: number[]) {
  return THRUSTER_IDS.map((n, k) => {
    const bit = 2 ** (n - 1);
    const y = mask.map((m) => (Math.floor(m / bit) % 2 === 1 ? n : null));
    return {
      x: time,
      y,
      name: `Th${n}`,
      type: "scatter",
      mode: "lines",
      connectgaps: false,
      line: { color: COLORS[k], width: 8, shape: "hv" },
      hovertemplate: `Th${n} %{x:.3f} s<extra></extra>`,
    };
  });
}

function thrusterLayout() {
  return layout("plotThrusters", "axisThruster", {
    showlegend: false,
    yaxis: { title: { text: t("axisThruster") }, range: [0.3, 8.7], dtick: 1, gridcolor: "#2a3142" },
    hovermode: "closest",
  });
}

export interface CompareHosts {
  angles: HTMLElement;
  rates: HTMLElement;
  orbit: HTMLElement;
}

export async function plotCompare(hosts: CompareHosts, d: Differences): Promise<void> {
  const P = await loadPlotly();
  const x = d.t_s;
  await Promise.all([
    P.react(
      hosts.angles,
      [line(x, d.roll_deg, "Δroll", COLORS[0]), line(x, d.pitch_deg, "Δpitch", COLORS[1]), line(x, d.yaw_deg, "Δyaw", COLORS[2])],
      layout("compareAngles", "axisAngle"),
      CONFIG,
    ),
    P.react(
      hosts.rates,
      [line(x, d.wx_deg_s, "Δωx", COLORS[0]), line(x, d.wy_deg_s, "Δωy", COLORS[1]), line(x, d.wz_deg_s, "Δωz", COLORS[2])],
      layout("compareRates", "axisRate"),
      CONFIG,
    ),
    P.react(
      hosts.orbit,
      [line(x, d.radius_m, "Δr (m)", COLORS[3]), line(x, d.speed_m_s, "Δ|v| (m/s)", COLORS[5], { yaxis: "y2" })],
      layout("compareOrbit", "axisRadius", {
        yaxis: { title: { text: "Δr (m)" }, gridcolor: "#2a3142", exponentformat: "power" },
        yaxis2: { title: { text: "Δ|v| (m/s)" }, overlaying: "y", side: "right", showgrid: false, exponentformat: "power" },
        margin: { l: 62, r: 62, t: 36, b: 40 },
      }),
      CONFIG,
    ),
  ]);
}

export async function purge(...hosts: HTMLElement[]): Promise<void> {
  if (!plotly) return;
  const P = await plotly;
  for (const el of hosts) P.purge(el);
}

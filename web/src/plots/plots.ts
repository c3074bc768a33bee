// Plots against time (Plotly, loaded on first use): speed, radius and altitude, roll/pitch/yaw,
// body rates, the thruster timeline; and the difference plots of a model comparison.
// Plotly brings zoom and hover; its toolbar keeps PNG, SVG, zoom and reset axes (nothing that
// talks to a network), out of the tab order: the keyboard reaches the same through each plot's
// one tools button (ui/plotFrame.ts).

import { type Key, lang, t } from "../i18n";
import type { Differences, Series } from "../model/timeseries";
import { col, maxAbs, sameShape } from "../model/timeseries";
import { THRUSTER_IDS } from "../model/layout";
import { eclipseBands } from "../model/eclipse";

// eslint-disable-next-line @typescript-eslint/no-explicit-any
type Plotly = any;
let plotly: Promise<Plotly> | null = null;

let loaded: Plotly | null = null;

export function loadPlotly(): Promise<Plotly> {
  plotly ??= import("plotly.js-basic-dist-min").then((m) => (loaded = m.default ?? m));
  return plotly;
}

/** Plotly when it has loaded (for work that cannot wait, as a print starting) */
export const plotlyNow = (): Plotly | null => loaded;

export const COLORS = ["#e5484d", "#30a46c", "#3e63dd", "#f5a524", "#8e4ec6", "#12a594", "#d6409f", "#6e56cf"];

const DASHES = ["solid", "dash", "dot"];
let revision = 0;

export function layout(titleKey: Key, yKey: Key, extra: Record<string, unknown> = {}) {
  return {
    title: { text: t(titleKey), font: { size: 14 }, x: 0.02 },
    margin: { l: 62, r: 16, t: 36, b: 40 },
    height: 260,
    autosize: true,
    paper_bgcolor: "rgba(0,0,0,0)",
    plot_bgcolor: "rgba(0,0,0,0)",
    font: { color: "#d8dde8", size: 11 },
    // automargin: the axis titles move clear of long tick labels (7350.12 m/s)
    xaxis: { title: { text: t("axisTime") }, gridcolor: "#2a3142", zerolinecolor: "#3a4356", automargin: true },
    yaxis: { title: { text: t(yKey), standoff: 8 }, gridcolor: "#2a3142", zerolinecolor: "#3a4356", exponentformat: "power", automargin: true },
    legend: { orientation: "h", y: 1.12, x: 1, xanchor: "right" },
    hovermode: "x unified",
    // the locale's decimal and thousands marks (7.350,148 in Spanish)
    separators: lang() === "es" ? ",." : ".,",
    // a new revision on every draw: data arrays Plotly has seen before are drawn again, not
    // autoranged from nothing (a language switch reused them and left [-1, 6] x [-1, 4])
    datarevision: ++revision,
    ...extra,
  };
}

/** a note in the plot's top-left corner (two traces coincide, a difference is round-off) */
function notes(texts: string[]) {
  return texts.map((text, k) => ({
    text,
    xref: "paper",
    yref: "paper",
    x: 0,
    y: 1 - k * 0.09,
    xanchor: "left",
    yanchor: "top",
    showarrow: false,
    font: { size: 10, color: "#ffd166" },
    bgcolor: "rgba(15,19,29,0.8)",
  }));
}

/** One config object per language and screen kind: Plotly.react redraws from nothing (newPlot)
 * when the config differs, and buttons made anew (new click functions) always differ. */
const configs = new Map<string, Record<string, unknown>>();

function config(P: Plotly) {
  const phone = window.matchMedia?.("(max-width: 640px)").matches ?? false;
  const key = `${lang()}|${phone}`;
  let c = configs.get(key);
  if (!c) {
    c = makeConfig(P, phone);
    configs.set(key, c);
  }
  return c;
}

function makeConfig(P: Plotly, phone: boolean) {
  // PNG and SVG both through exportPlot: dark text on white, named by run and plot
  const png = {
    name: "downloadPng",
    title: t("downloadPng"),
    icon: P.Icons?.camera,
    click: (gd: HTMLElement) => void exportPlot(gd, "png"),
  };
  const svg = {
    name: "downloadSvg",
    title: t("downloadSvg"),
    icon: P.Icons?.disk ?? P.Icons?.camera,
    click: (gd: HTMLElement) => void exportPlot(gd, "svg"),
  };
  return {
    responsive: true,
    displaylogo: false,
    showSendToCloud: false,
    showEditInChartStudio: false,
    showLink: false,
    plotlyServerURL: "",
    showTips: false,
    // only what helps: PNG, SVG, zoom, reset axes
    modeBarButtons: [[png, svg, "zoom2d", "resetScale2d"]],
    // on a phone the toolbar would sit on the plot's title: the tools button has the same
    displayModeBar: phone ? false : "hover",
  };
}

/** draw, then keep the toolbar's buttons out of the tab order (the tools button has them) */
export async function draw(P: Plotly, host: HTMLElement, data: unknown[], lay: unknown): Promise<void> {
  await P.react(host, data, lay, config(P));
  const untab = () => host.querySelectorAll(".modebar-btn").forEach((b) => b.setAttribute("tabindex", "-1"));
  untab();
  const gd = host as HTMLElement & { on?: (ev: string, fn: () => void) => void; _untab?: boolean };
  if (!gd._untab && gd.on) {
    gd.on("plotly_afterplot", untab);
    gd._untab = true;
  }
}

/** a file name's part: letters, digits, dots and dashes */
const safe = (text: string) => text.replace(/[^\w.-]+/g, "-").replace(/^-+|-+$/g, "").slice(0, 80);

/** "impulso-<run>-<plot>": the run (or campaign) on show, from the nearest `data-export-name`
 * above the plot (the page sets it), and the plot's own name (its `data-export-name`, else its id:
 * plot-speed -> speed, cmp-angles -> compare-angles) */
export function exportFileName(host: HTMLElement): string {
  const owner = host.parentElement?.closest<HTMLElement>("[data-export-name]")?.dataset.exportName ?? "";
  const plot = host.dataset.exportName ?? host.id.replace(/^plot-/, "").replace(/^cmp-/, "compare-");
  return ["impulso", safe(owner), safe(plot)].filter(Boolean).join("-");
}

/** the plot's layout for a file: dark text and grid on white, as the print view draws it */
export function paperLayout(layout: Record<string, unknown>): Record<string, unknown> {
  const out = structuredClone(layout) as Record<string, Record<string, unknown> | unknown>;
  const INK = "#1b1f29";
  out.paper_bgcolor = "#ffffff";
  out.plot_bgcolor = "#ffffff";
  out.font = { ...((out.font as object) ?? {}), color: INK };
  for (const [key, axis] of Object.entries(out)) {
    if (!/^[xy]axis\d*$/.test(key) || !axis || typeof axis !== "object") continue;
    Object.assign(axis, { gridcolor: "#d0d4dc", zerolinecolor: "#9aa3b2", linecolor: "#9aa3b2", tickfont: { color: INK } });
    const title = (axis as { title?: unknown }).title;
    if (title && typeof title === "object") (title as Record<string, unknown>).font = { ...(((title as { font?: object }).font) ?? {}), color: INK };
  }
  const title = out.title as { font?: object } | undefined;
  if (title && typeof title === "object") title.font = { ...(title.font ?? {}), color: INK };
  if (Array.isArray(out.annotations)) {
    out.annotations = (out.annotations as Record<string, unknown>[]).map((a) => ({ ...a, font: { ...((a.font as object) ?? {}), color: "#6b4e00" }, bgcolor: "rgba(255,255,255,0.9)" }));
  }
  return out;
}

export async function exportPlot(host: HTMLElement, format: "png" | "svg"): Promise<void> {
  const P = await loadPlotly();
  const gd = host as HTMLElement & { data?: unknown[]; layout?: Record<string, unknown> };
  const width = host.clientWidth || 700;
  const height = (gd.layout?.height as number | undefined) ?? 260;
  const url: string = await P.toImage({ data: gd.data ?? [], layout: { ...paperLayout(gd.layout ?? {}), width, height } }, { format, width, height, scale: format === "png" ? 2 : 1 });
  const a = document.createElement("a");
  a.href = url;
  a.download = `${exportFileName(host)}.${format}`;
  document.body.append(a);
  a.click();
  a.remove();
}

export async function resetAxes(host: HTMLElement): Promise<void> {
  const P = await loadPlotly();
  await P.relayout(host, { "xaxis.autorange": true, "yaxis.autorange": true, "yaxis2.autorange": true });
}

export function line(x: number[], y: number[], name: string, color: string, extra: Record<string, unknown> = {}, k = 0) {
  return { x, y, name, type: "scatter", mode: "lines", line: { color, width: 1.8, dash: DASHES[k % DASHES.length] }, ...extra };
}

/** the notes for traces that coincide ("ωy and ωz coincide") */
function coincidences(traces: { name: string; y: number[] }[]): string[] {
  const out: string[] = [];
  for (let i = 0; i < traces.length; i++) {
    for (let j = i + 1; j < traces.length; j++) {
      if (sameShape(traces[i].y, traces[j].y)) out.push(t("coincide", { a: traces[i].name, b: traces[j].name }));
    }
  }
  return out;
}

export interface PlotHosts {
  speed: HTMLElement;
  radius: HTMLElement;
  angles: HTMLElement;
  rates: HTMLElement;
  thrusters: HTMLElement;
}

/** Draw the first plot, mark it (`impulso:first-plot`, which the page's timings read), let the
 * browser paint, then draw the rest: the first plot does not wait for the other four. */
export async function firstThenRest(draws: (() => Promise<void>)[]): Promise<void> {
  const [first, ...rest] = draws;
  if (first) await first();
  performance.mark("impulso:first-plot");
  await new Promise((r) => requestAnimationFrame(() => r(null)));
  await Promise.all(rest.map((d) => d()));
}

export async function plotRun(hosts: PlotHosts, s: Series): Promise<void> {
  const P = await loadPlotly();
  const time = col(s, "t_s");
  const deg = (c: string) => col(s, c).map((v) => (v * 180) / Math.PI);
  const km = (c: string) => col(s, c).map((v) => v / 1000);
  const r = col(s, "radius_m");
  const dr = r.map((v) => v - r[0]);
  const alt = km("altitude_m");
  const altName = t("altitudeWord");
  const angles = [
    { name: "roll", y: col(s, "roll_deg") },
    { name: "pitch", y: col(s, "pitch_deg") },
    { name: "yaw", y: col(s, "yaw_deg") },
  ];
  const rates = [
    { name: "ωx", y: deg("wx_rad_s") },
    { name: "ωy", y: deg("wy_rad_s") },
    { name: "ωz", y: deg("wz_rad_s") },
  ];
  // a zero rate (ωx of a pitch-yaw burn) is no news; only moving traces that coincide are
  const moving = (tr: { name: string; y: number[] }[]) => tr.filter((x) => maxAbs(x.y) > 0);
  const radiusNotes = sameShape(dr, alt) ? [t("coincide", { a: "Δr", b: altName })] : [];
  const shapes = eclipseBands(s);
  await firstThenRest([
    () => draw(P, hosts.speed, [line(time, col(s, "speed_m_s"), "|v|", COLORS[2])], layout("plotSpeed", "axisSpeed", { showlegend: false, shapes })),
    () =>
      draw(
        P,
        hosts.radius,
        [
          line(time, dr, "Δr", COLORS[3], {
            customdata: km("radius_m"),
            hovertemplate: `Δr %{y:.4f} m · r %{customdata:.6f} km<extra></extra>`,
          }),
          // the altitude is drawn dotted and wider: on its own axis it lies on Δr
          line(time, alt, altName, COLORS[5], { yaxis: "y2", hovertemplate: `%{y:.6f} km<extra></extra>`, line: { color: COLORS[5], width: 3, dash: "dot" } }),
        ],
        layout("plotRadius", "axisRadius", {
          yaxis: { title: { text: t("axisRadius"), standoff: 8 }, gridcolor: "#2a3142", zerolinecolor: "#3a4356", automargin: true },
          // no fixed format: ticks get the digits that tell them apart (not 1000.0000 five times)
          yaxis2: { title: { text: t("axisAltitude"), standoff: 8 }, overlaying: "y", side: "right", showgrid: false, automargin: true, exponentformat: "none", hoverformat: ".6f" },
          margin: { l: 62, r: 30, t: 36, b: 40 },
          annotations: notes(radiusNotes),
          shapes,
        }),
      ),
    () =>
      draw(
        P,
        hosts.angles,
        angles.map((a, k) => line(time, a.y, a.name, COLORS[k], {}, k)),
        layout("plotAngles", "axisAngle", { annotations: notes(coincidences(moving(angles))), shapes }),
      ),
    () =>
      draw(
        P,
        hosts.rates,
        rates.map((a, k) => line(time, a.y, a.name, COLORS[k], {}, k)),
        layout("plotRates", "axisRate", { annotations: notes(coincidences(moving(rates))), shapes }),
      ),
    () => draw(P, hosts.thrusters, thrusterTraces(time, col(s, "thrusters_on")), { ...thrusterLayout(), shapes }),
  ]);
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
    draw(P, hosts.speed, [], empty("plotSpeed", "axisSpeed")),
    draw(P, hosts.radius, [], empty("plotRadius", "axisRadius")),
    draw(P, hosts.angles, [], empty("plotAngles", "axisAngle")),
    draw(P, hosts.rates, [], empty("plotRates", "axisRate")),
    draw(P, hosts.thrusters, [], th),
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

/** the numerical floors of the orbit differences: below them a difference is round-off */
export interface Floors {
  radius_m: number;
  speed_m_s: number;
}

export async function plotCompare(
  hosts: CompareHosts,
  d: Differences,
  floors: Floors,
  titles: [Key, Key, Key] = ["compareAngles", "compareRates", "compareOrbit"],
  shapes: ReturnType<typeof eclipseBands> = [],
): Promise<void> {
  const P = await loadPlotly();
  const x = d.t_s;
  const tri = (names: [string, number[]][]) => names.map(([n, y], k) => line(x, y, n, COLORS[k], {}, k));
  const orbitNotes: string[] = [];
  if (maxAbs(d.radius_m) < floors.radius_m) orbitNotes.push(t("belowFloor", { name: "Δr", floor: `${floors.radius_m.toExponential(0)} m` }));
  if (maxAbs(d.speed_m_s) < floors.speed_m_s) orbitNotes.push(t("belowFloor", { name: "Δ|v|", floor: `${floors.speed_m_s.toExponential(0)} m/s` }));
  await Promise.all([
    draw(P, hosts.angles, tri([["Δroll", d.roll_deg], ["Δpitch", d.pitch_deg], ["Δyaw", d.yaw_deg]]), layout(titles[0], "axisAngle", { shapes })),
    draw(P, hosts.rates, tri([["Δωx", d.wx_deg_s], ["Δωy", d.wy_deg_s], ["Δωz", d.wz_deg_s]]), layout(titles[1], "axisRate", { shapes })),
    draw(
      P,
      hosts.orbit,
      // round-off is drawn faint: it is there to be seen, not to be read as a finding
      [
        line(x, d.radius_m, "Δr (m)", COLORS[3], { opacity: maxAbs(d.radius_m) < floors.radius_m ? 0.35 : 1 }),
        line(x, d.speed_m_s, "Δ|v| (m/s)", COLORS[5], { yaxis: "y2", opacity: maxAbs(d.speed_m_s) < floors.speed_m_s ? 0.35 : 1 }, 1),
      ],
      layout(titles[2], "axisRadius", {
        yaxis: { title: { text: "Δr (m)", standoff: 8 }, gridcolor: "#2a3142", exponentformat: "power", automargin: true },
        yaxis2: { title: { text: "Δ|v| (m/s)", standoff: 8 }, overlaying: "y", side: "right", showgrid: false, exponentformat: "power", automargin: true },
        margin: { l: 62, r: 30, t: 36, b: 40 },
        annotations: notes(orbitNotes),
        shapes,
      }),
    ),
  ]);
}

/** two runs on the five plots of a run: A solid, B dashed, one colour per quantity */
export async function plotOverlay(hosts: PlotHosts, a: Series, b: Series, names: [string, string]): Promise<void> {
  const P = await loadPlotly();
  const shapes = eclipseBands(a); // run A's shadow
  const runs: [Series, string, string][] = [
    [a, names[0], "solid"],
    [b, names[1], "dash"],
  ];
  const per = (f: (s: Series) => number[], label: string, color: string) =>
    runs.map(([s, name, dash]) => ({ x: col(s, "t_s"), y: f(s), name: `${label} ${name}`, type: "scatter", mode: "lines", line: { color, width: 1.8, dash } }));
  const deg = (c: string) => (s: Series) => col(s, c).map((v) => (v * 180) / Math.PI);
  const dr = (s: Series) => {
    const r = col(s, "radius_m");
    return r.map((v) => v - r[0]);
  };
  await Promise.all([
    draw(P, hosts.speed, per((s) => col(s, "speed_m_s"), "|v|", COLORS[2]), layout("plotSpeed", "axisSpeed", { shapes })),
    draw(P, hosts.radius, per(dr, "Δr", COLORS[3]), layout("plotRadius", "axisRadius", { shapes })),
    draw(
      P,
      hosts.angles,
      [...per((s) => col(s, "roll_deg"), "roll", COLORS[0]), ...per((s) => col(s, "pitch_deg"), "pitch", COLORS[1]), ...per((s) => col(s, "yaw_deg"), "yaw", COLORS[2])],
      layout("plotAngles", "axisAngle", { legend: { orientation: "h", y: -0.3 }, height: 300, shapes }),
    ),
    draw(
      P,
      hosts.rates,
      [...per(deg("wx_rad_s"), "ωx", COLORS[0]), ...per(deg("wy_rad_s"), "ωy", COLORS[1]), ...per(deg("wz_rad_s"), "ωz", COLORS[2])],
      layout("plotRates", "axisRate", { legend: { orientation: "h", y: -0.3 }, height: 300, shapes }),
    ),
    // each thruster's bar split in two: A just below its line, B just above
    draw(
      P,
      hosts.thrusters,
      runs.flatMap(([s, name], k) =>
        thrusterTraces(col(s, "t_s"), col(s, "thrusters_on")).map((tr) => ({
          ...tr,
          name: `${tr.name} ${name}`,
          y: tr.y.map((v) => (v === null ? null : v + (k ? 0.18 : -0.18))),
          line: { ...tr.line, width: 4 },
          opacity: k ? 0.6 : 1,
        })),
      ),
      { ...thrusterLayout(), shapes },
    ),
  ]);
}

export async function purge(...hosts: HTMLElement[]): Promise<void> {
  if (!plotly) return;
  const P = await plotly;
  for (const el of hosts) P.purge(el);
}

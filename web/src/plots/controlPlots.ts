// The control columns of a run that had `control:` (docs/control.md): the torque command held
// over each period, and the attitude error to the mode's target with the mode on its own axis.

import { type Key, t } from "../i18n";
import { type Series, col } from "../model/timeseries";
import { MODE_KINDS } from "../model/controlDraft";
import { eclipseBands } from "../model/eclipse";
import { COLORS, draw, layout, line, loadPlotly } from "./plots";

export const CONTROL_COLUMNS = ["torque_cmd_x_N_m", "torque_cmd_y_N_m", "torque_cmd_z_N_m", "attitude_error_deg", "mode"];

export const hasControl = (s: Series): boolean => CONTROL_COLUMNS.every((c) => s.columns.includes(c));

export interface ControlHosts {
  torque: HTMLElement;
  error: HTMLElement;
}

export async function plotControl(hosts: ControlHosts, s: Series): Promise<void> {
  const P = await loadPlotly();
  const time = col(s, "t_s");
  const torque = ["x", "y", "z"].map((a, k) => line(time, col(s, `torque_cmd_${a}_N_m`), `τ${a}`, COLORS[k], { line: { color: COLORS[k], width: 1.6, shape: "hv" } }, k));
  const modes = MODE_KINDS.map((m) => t(`mode_${m}` as Key));
  const shapes = eclipseBands(s);
  await Promise.all([
    draw(P, hosts.torque, torque, layout("plotTorque", "axisTorque", { shapes })),
    draw(
      P,
      hosts.error,
      [
        line(time, col(s, "attitude_error_deg"), t("axisAttError"), COLORS[3]),
        line(time, col(s, "mode"), t("axisMode"), COLORS[4], { yaxis: "y2", line: { color: COLORS[4], width: 2, shape: "hv", dash: "dot" } }),
      ],
      layout("plotAttError", "axisAttError", {
        yaxis2: {
          title: { text: t("axisMode"), standoff: 8 },
          overlaying: "y",
          side: "right",
          showgrid: false,
          range: [-0.3, MODE_KINDS.length - 0.7],
          tickvals: MODE_KINDS.map((_, k) => k),
          ticktext: modes,
          automargin: true,
        },
        margin: { l: 62, r: 30, t: 36, b: 40 },
        shapes,
      }),
    ),
  ]);
}

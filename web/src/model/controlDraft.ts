// The Control panel's text and the scenario's `control:` section (docs/control.md), both ways.
// The panel keeps what was typed as text (as the form does): a field that is not a number is
// sent as null, and the server names it.

import type { Scenario } from "../api/client";
import type { Lang } from "../i18n";
import { readNumber } from "./numberText";

export type Control = NonNullable<Scenario["control"]>;
export type ModeKind = "detumble" | "hold" | "slew" | "point";
export const MODE_KINDS: ModeKind[] = ["detumble", "hold", "slew", "point"];
export const TOWARD = ["velocity", "anti_velocity", "nadir", "zenith", "inertial"] as const;

export interface ModeDraft {
  at: string;
  mode: ModeKind;
  reference: "lvlh" | "eci";
  yaw: string;
  pitch: string;
  roll: string;
  maxRate: string;
  axis: [string, string, string];
  toward: (typeof TOWARD)[number];
  direction: [string, string, string];
}

export interface ControlDraft {
  on: boolean;
  rate: string;
  bandwidth: string;
  damping: string;
  modes: ModeDraft[];
}

/** docs/control.md's defaults: 10 Hz, 0.05 Hz bandwidth, damping 0.9 */
export function newMode(at = "0", mode: ModeKind = "detumble"): ModeDraft {
  return { at, mode, reference: "lvlh", yaw: "0", pitch: "0", roll: "0", maxRate: "1", axis: ["1", "0", "0"], toward: "velocity", direction: ["1", "0", "0"] };
}

export const DEFAULT_DRAFT: ControlDraft = { on: false, rate: "10", bandwidth: "0.05", damping: "0.9", modes: [newMode()] };

const text = (x: unknown, fallback: string): string => (typeof x === "number" ? String(x) : fallback);
const vec = (v: unknown, fallback: [string, string, string]): [string, string, string] =>
  Array.isArray(v) && v.length === 3 ? [text(v[0], "0"), text(v[1], "0"), text(v[2], "0")] : fallback;

export function draftFromControl(c: Control | null | undefined): ControlDraft {
  if (!c) return structuredClone(DEFAULT_DRAFT);
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  const modes = (c.modes as any[]).map((m) => {
    const d = newMode(text(m.at_s, "0"), m.mode);
    return {
      ...d,
      reference: m.reference ?? d.reference,
      yaw: text(m.yaw_deg, d.yaw),
      pitch: text(m.pitch_deg, d.pitch),
      roll: text(m.roll_deg, d.roll),
      maxRate: text(m.max_rate_deg_s, d.maxRate),
      axis: vec(m.axis_b, d.axis),
      toward: m.toward ?? d.toward,
      direction: vec(m.direction_eci, d.direction),
    };
  });
  return {
    on: true,
    rate: text(c.rate_hz, DEFAULT_DRAFT.rate),
    bandwidth: text(c.gains?.bandwidth_hz, DEFAULT_DRAFT.bandwidth),
    damping: text(c.gains?.damping, DEFAULT_DRAFT.damping),
    modes,
  };
}

/** a number, or null for text that is not one (the server then says "is not a number") */
const numIn = (s: string, lang?: Lang): number => {
  const x = readNumber(s, lang);
  return (Number.isFinite(x) ? x : null) as number;
};

/** the scenario's control section, or null when control is off */
export function controlFromDraft(d: ControlDraft, lang?: Lang): Control | null {
  if (!d.on) return null;
  const num = (s: string) => numIn(s, lang);
  const modes = d.modes.map((m) => {
    const at_s = num(m.at);
    switch (m.mode) {
      case "detumble":
        return { at_s, mode: "detumble" as const };
      case "hold":
        return { at_s, mode: "hold" as const, reference: m.reference, yaw_deg: num(m.yaw), pitch_deg: num(m.pitch), roll_deg: num(m.roll) };
      case "slew":
        return {
          at_s,
          mode: "slew" as const,
          reference: m.reference,
          yaw_deg: num(m.yaw),
          pitch_deg: num(m.pitch),
          roll_deg: num(m.roll),
          max_rate_deg_s: num(m.maxRate),
        };
      case "point":
        return {
          at_s,
          mode: "point" as const,
          axis_b: m.axis.map(num),
          toward: m.toward,
          ...(m.toward === "inertial" ? { direction_eci: m.direction.map(num) } : {}),
        };
    }
  });
  return { rate_hz: num(d.rate), law: "pd", gains: { bandwidth_hz: num(d.bandwidth), damping: num(d.damping) }, modes } as Control;
}

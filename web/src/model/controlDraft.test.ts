import { describe, expect, it } from "vitest";
import { type Control, controlFromDraft, draftFromControl, newMode } from "./controlDraft";

// the cubesat-3u-control preset's section (docs/control.md)
const PRESET = {
  rate_hz: 10,
  law: "pd",
  gains: { bandwidth_hz: 0.05, damping: 0.9 },
  modes: [
    { at_s: 0, mode: "detumble" },
    { at_s: 60, mode: "hold", reference: "lvlh", yaw_deg: 0, pitch_deg: 0, roll_deg: 0 },
    { at_s: 200, mode: "slew", reference: "lvlh", yaw_deg: 90, pitch_deg: 0, roll_deg: 0, max_rate_deg_s: 1.5 },
    { at_s: 400, mode: "point", axis_b: [1, 0, 0], toward: "nadir" },
  ],
} as unknown as Control;

describe("the Control panel's draft", () => {
  it("round-trips a control section", () => {
    expect(controlFromDraft(draftFromControl(PRESET))).toEqual(PRESET);
  });
  it("is null when off, and keeps typed text as null numbers for the server to name", () => {
    const d = draftFromControl(PRESET);
    expect(controlFromDraft({ ...d, on: false })).toBeNull();
    const typed = { ...d, rate: "ten", modes: [{ ...newMode("0", "hold"), yaw: "1x5" }] };
    const c = controlFromDraft(typed) as unknown as { rate_hz: number | null; modes: { yaw_deg: number | null }[] };
    expect(c.rate_hz).toBeNull();
    expect(c.modes[0].yaw_deg).toBeNull();
    expect(draftFromControl(null).on).toBe(false);
  });
  it("sends an inertial direction only when pointing at one", () => {
    const point = { ...newMode("0", "point"), toward: "inertial" as const, direction: ["0", "0", "1"] as [string, string, string] };
    const c = controlFromDraft({ ...draftFromControl(PRESET), modes: [point] }) as unknown as { modes: Record<string, unknown>[] };
    expect(c.modes[0]).toEqual({ at_s: 0, mode: "point", axis_b: [1, 0, 0], toward: "inertial", direction_eci: [0, 0, 1] });
  });
});

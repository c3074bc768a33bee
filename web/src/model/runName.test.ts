import { describe, expect, it } from "vitest";
import { emptyThrusters, type FormState, type FormValues } from "./form";
import { changes, defaultRunName, SHORT } from "./runName";

const values = { duration: "10", thrust: "1", altitude: "1000", mass: "5", lx: "0.1", ly: "0.1", lz: "0.1", yaw: "0", pitch: "0", roll: "0", position: "0", name: "thesis", outputStep: "0.01", orbitKind: "circular", inclination: "0", raan: "0", aKm: "", ecc: "", argp: "", nu: "", reference: "lvlh", rateX: "0", rateY: "0", rateZ: "0", isp: "", gravity: "point_mass", gravityGradient: "false", model: "nonlinear", method: "dop853", rtol: "", step: "" } as FormValues;
const preset = (): FormState => ({ values: { ...values }, thrusters: emptyThrusters() });

describe("default run names", () => {
  it("lists the changed fields and thrusters", () => {
    const f = preset();
    f.values.mass = "6";
    f.values.duration = "10.0"; // the same number
    f.thrusters[0] = { on: true, pulses: [{ start: "5", end: "5.05" }] };
    expect(changes(f, preset())).toEqual(["m=6", "Th1 5–5.05 s"]);
  });

  it("names the preset, the changes and the time", () => {
    const f = preset();
    f.thrusters[0] = { on: true, pulses: [{ start: "5", end: "5.05" }] };
    const name = defaultRunName(f, preset(), { preset: "thesis", short: SHORT, at: new Date(2026, 11, 15, 7, 56, 25), locale: "en-GB" });
    expect(name).toBe("thesis · Th1 5–5.05 s · 07:56:25");
  });

  it("two runs a second apart get different names", () => {
    const f = preset();
    const a = defaultRunName(f, preset(), { preset: "thesis", short: SHORT, at: new Date(2026, 0, 1, 8, 0, 0), locale: "en-GB" });
    const b = defaultRunName(f, preset(), { preset: "thesis", short: SHORT, at: new Date(2026, 0, 1, 8, 0, 1), locale: "en-GB" });
    expect(a).not.toBe(b);
  });

  it("rounds long numbers to 6 significant digits (a campaign sample's firing times)", () => {
    const f = preset();
    f.values.mass = "4.876543219876";
    f.thrusters[0] = { on: true, pulses: [{ start: "5.000325622037492", end: "5.050325622037492" }] };
    expect(changes(f, preset())).toEqual(["m=4.87654", "Th1 5.00033–5.05033 s"]);
    expect(changes(f, preset()).join(" ")).not.toMatch(/\d{7}/);
  });
});

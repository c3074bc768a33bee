import { describe, expect, it } from "vitest";
import { emptyThrusters, type FormState, type FormValues } from "./form";
import { isNumberText, localIssues } from "./checks";

function form(values: Partial<FormValues> = {}): FormState {
  const base = { duration: "10", thrust: "1", altitude: "1000", mass: "5", lx: "0.1", ly: "0.1", lz: "0.1", yaw: "0", pitch: "0", roll: "0", position: "0", name: "x", outputStep: "0.01", orbitKind: "circular", inclination: "0", raan: "0", aKm: "", ecc: "", argp: "", nu: "", reference: "lvlh", rateX: "0", rateY: "0", rateZ: "0", isp: "", gravity: "point_mass", gravityGradient: "false", model: "nonlinear", method: "dop853", rtol: "", step: "" } as FormValues;
  return { values: { ...base, ...values }, thrusters: emptyThrusters() };
}

describe("local checks", () => {
  it("knows a number from text", () => {
    expect(isNumberText("5.05")).toBe(true);
    expect(isNumberText("1e-3")).toBe(true);
    expect(isNumberText("1x5")).toBe(false);
    expect(isNumberText("abc")).toBe(false);
    expect(isNumberText("")).toBe(false);
  });

  it("names a number field holding text", () => {
    expect(localIssues(form({ mass: "abc" }))).toEqual([{ control: "f-mass", kind: "notNumber", field: "mass" }]);
    expect(localIssues(form({ isp: "" }))).toEqual([]); // empty optional: the default
  });

  it("speaks of the field's degree and order only with the EGM2008 field (hidden otherwise)", () => {
    expect(localIssues(form({ gravity: "4", gravityDegree: "abc", gravityOrder: "" }))).toEqual([]);
    expect(localIssues(form({ gravity: "egm2008", gravityDegree: "abc", gravityOrder: "" }))).toEqual([
      { control: "f-gravityDegree", kind: "notNumber", field: "gravityDegree" },
    ]);
  });

  it("names a pulse that ends before it starts, only for thrusters that are on", () => {
    const f = form();
    expect(localIssues(f)).toEqual([]);
    f.thrusters[0].on = true; // 0 / 0
    expect(localIssues(f)).toEqual([{ control: "th1-p0-end", kind: "endBeforeStart" }]);
    f.thrusters[0].pulses[0] = { start: "5", end: "5.05" };
    expect(localIssues(f)).toEqual([]);
  });
});

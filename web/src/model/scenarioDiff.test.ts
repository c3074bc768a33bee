import { describe, expect, it } from "vitest";
import { flatten, scenarioDiff } from "./scenarioDiff";

describe("scenario differences", () => {
  it("flattens to paths, vectors as one leaf", () => {
    expect([...flatten({ a: { b: 1 }, size_m: [0.1, 0.2], f: [{ t: 1 }] })]).toEqual([
      ["a.b", "1"],
      ["size_m", "[0.1, 0.2]"],
      ["f[0].t", "1"],
    ]);
  });

  it("lists changed, added and removed fields, not the name", () => {
    const a = { name: "x", spacecraft: { mass_kg: 5 }, firings: [{ thruster: 1, start_s: 5, end_s: 5.05 }] };
    const b = { name: "y", spacecraft: { mass_kg: 6 }, firings: [] };
    expect(scenarioDiff(a, b)).toEqual([
      { path: "spacecraft.mass_kg", a: "5", b: "6" },
      { path: "firings[0].thruster", a: "1", b: "—" },
      { path: "firings[0].start_s", a: "5", b: "—" },
      { path: "firings[0].end_s", a: "5.05", b: "—" },
      { path: "firings", a: "—", b: "[]" },
    ]);
  });
});

import { describe, expect, it } from "vitest";
import { MU_EARTH, R_EARTH, conicFromState, conicPoints, heightsKm } from "./orbit";

describe("conics", () => {
  const r = 7378137;
  const vc = Math.sqrt(MU_EARTH / r);
  it("a circular orbit is a circle of its radius", () => {
    const c = conicFromState([r, 0, 0], [0, vc, 0]);
    expect(c.e).toBeLessThan(1e-12);
    expect(c.a).toBeCloseTo(r, 3);
    for (const p of conicPoints(c, 16)) expect(Math.hypot(...p)).toBeCloseTo(r, 3);
  });
  it("a 0.01 m/s along-track impulse raises a by 20.076 m (docs/validation.md)", () => {
    const c = conicFromState([r, 0, 0], [0, vc + 0.01, 0]);
    expect(c.a - r).toBeCloseTo(20.076, 2);
    expect(c.e).toBeCloseTo(2.721e-6, 8);
  });
  it("an escape trajectory is drawn open, out to the radius asked", () => {
    const c = conicFromState([r, 0, 0], [0, vc * 1.6, 0]);
    expect(c.e).toBeGreaterThan(1);
    const pts = conicPoints(c, 64, 5 * r);
    for (const p of pts) expect(Math.hypot(...p)).toBeLessThanOrEqual(5 * r * 1.0001);
  });
  it("names an orbit's perigee and apogee heights", () => {
    const circ = heightsKm(conicFromState([r, 0, 0], [0, vc, 0]));
    expect(circ.perigee_km).toBeCloseTo((r - R_EARTH) / 1e3, 6);
    expect(circ.apogee_km).toBeCloseTo((r - R_EARTH) / 1e3, 6);
    const raised = heightsKm(conicFromState([r, 0, 0], [0, vc + 10, 0]));
    expect(raised.perigee_km).toBeCloseTo(1000, 3); // the impulse point stays the perigee
    expect(raised.apogee_km).toBeGreaterThan(1000 + 0.02 * 1000);
    expect(heightsKm(conicFromState([r, 0, 0], [0, vc * 1.6, 0])).apogee_km).toBe(Infinity);
  });
});

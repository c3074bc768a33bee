import { describe, expect, it } from "vitest";
import { sunDirectionAt } from "./sun";

const deg = (x: number) => (x * 180) / Math.PI;

describe("the Sun's direction", () => {
  it("crosses the equator at right ascension 0 at the March equinox of 2000", () => {
    // 2000-03-20 07:35 UT (the equinox): declination 0, right ascension 0
    const [x, y, z] = sunDirectionAt("2000-03-20T07:35:00Z", 0);
    expect(Math.abs(deg(Math.asin(z)))).toBeLessThan(0.02);
    expect(Math.abs(deg(Math.atan2(y, x)))).toBeLessThan(0.05);
  });

  it("stands at the obliquity at the June solstice and is a unit vector", () => {
    const u = sunDirectionAt("2026-06-21T08:24:00Z", 0);
    expect(Math.hypot(...u)).toBeCloseTo(1, 12);
    expect(deg(Math.asin(u[2]))).toBeCloseTo(23.44, 1);
    // six months on, the other solstice: the opposite declination
    const w = sunDirectionAt("2026-06-21T08:24:00Z", 183 * 86400 - 0.5 * 86400);
    expect(deg(Math.asin(w[2]))).toBeCloseTo(-23.44, 0);
  });
});

import { describe, expect, it } from "vitest";
import { gmstAtDeg, gmstDeg, julianDate } from "./sidereal";

describe("Greenwich mean sidereal time", () => {
  it("matches Vallado's example 3-5 (1992-08-20 12:14 UT1: 152.578787810°)", () => {
    expect(gmstDeg(Date.UTC(1992, 7, 20, 12, 14))).toBeCloseTo(152.57878781, 6);
    expect(gmstAtDeg("1992-08-20T12:14:00Z", 0)).toBeCloseTo(152.57878781, 6);
    expect(gmstAtDeg("1992-08-20T12:14:00", 0)).toBeCloseTo(152.57878781, 6); // no offset: UTC
  });
  it("advances one sidereal turn a sidereal day, 360.9856° a solar day", () => {
    expect(julianDate(Date.UTC(2000, 0, 1, 12))).toBe(2451545.0);
    const a = gmstAtDeg("2026-01-01T00:00:00Z", 0);
    const day = (gmstAtDeg("2026-01-01T00:00:00Z", 86400) - a + 360) % 360;
    expect(day).toBeCloseTo(0.9856, 3);
    expect((gmstAtDeg("2026-01-01T00:00:00Z", 10) - a) * 3600).toBeCloseTo((10 * 15.04107) , 1); // ″ of arc
  });
});

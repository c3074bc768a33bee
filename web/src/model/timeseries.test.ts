import { describe, expect, it } from "vitest";
import { differences, locate, maskAt, maxAbs, numericalFloor, sameShape, wrapDeg, type Series } from "./timeseries";

function series(n: number, f: (t: number) => Record<string, number>): Series {
  const rows: Record<string, number>[] = Array.from({ length: n }, (_, i) => ({ t_s: i * 0.5, ...f(i * 0.5) }));
  const columns = Object.keys(rows[0]);
  const data: Record<string, number[]> = {};
  for (const c of columns) data[c] = rows.map((r) => r[c]);
  return { columns, rows: n, data };
}

describe("locate", () => {
  const t = [0, 1, 2, 4];
  it("finds the row and the fraction", () => {
    expect(locate(t, -1)).toEqual({ i: 0, f: 0 });
    expect(locate(t, 0.25)).toEqual({ i: 0, f: 0.25 });
    expect(locate(t, 3)).toEqual({ i: 2, f: 0.5 });
    expect(locate(t, 9)).toEqual({ i: 3, f: 0 });
  });
});

describe("maskAt", () => {
  it("holds a row's mask until the next row", () => {
    const s = series(5, (t) => ({ thrusters_on: t >= 1 && t < 1.5 ? 1 : 0 }));
    expect(maskAt(s, 0.9)).toBe(0);
    expect(maskAt(s, 1.2)).toBe(1);
    expect(maskAt(s, 1.5)).toBe(0);
  });
});

describe("differences", () => {
  it("wraps angles and converts rates to deg/s", () => {
    const cols = (yaw: number, wz: number, r: number) => ({ roll_deg: 0, pitch_deg: 0, yaw_deg: yaw, wx_rad_s: 0, wy_rad_s: 0, wz_rad_s: wz, radius_m: r, speed_m_s: 1, a_m: r });
    const a = series(3, () => cols(179, 0, 7e6));
    const b = series(3, () => cols(-179, Math.PI / 180, 7e6 + 2));
    const d = differences(a, b);
    expect(d.yaw_deg).toEqual([2, 2, 2].map((x) => expect.closeTo(x, 9)));
    d.wz_deg_s.forEach((x) => expect(x).toBeCloseTo(1, 12));
    expect(maxAbs(d.radius_m)).toBeCloseTo(2, 9);
  });
  it("wrapDeg", () => {
    expect(wrapDeg(190)).toBeCloseTo(-170);
    expect(wrapDeg(-190)).toBeCloseTo(170);
    expect(wrapDeg(45)).toBe(45);
  });
});

describe("coincident traces", () => {
  it("finds two traces of one shape on different scales", () => {
    const r = [7378137, 7378137.5, 7378140];
    expect(sameShape(r.map((v) => v - r[0]), r.map((v) => (v - 6378137) / 1000))).toBe(true);
    expect(sameShape([0, 1, 2], [0, 2, 1])).toBe(false);
    expect(sameShape([1, 1, 1], [1, 1, 1])).toBe(true);
    expect(sameShape([1, 1, 1], [0, 0, 0])).toBe(false);
  });
  it("puts the floor of a radius at micrometres", () => {
    expect(numericalFloor([7.4e6, -7.4e6])).toBeCloseTo(7.4e-6, 12);
  });
});

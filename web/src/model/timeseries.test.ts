import { describe, expect, it } from "vitest";
import { canonicalEuler, differences, locate, rotationBetweenDeg, maskAt, maxAbs, numericalFloor, sameShape, wrapDeg, type Series } from "./timeseries";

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
  it("compares the angles in one form, with no wrap jump, and gives the rotation between the attitudes", () => {
    // the thesis case at 2 N (issue 17, item 8): the linear model's pitch runs past -90° to -171°
    // while the coupled model's stays within ±90°; wrapped raw, Δpitch leapt from -179° to +151°
    const rows = [
      { a: [83.7, 25.1, 151.6], b: [0, -153.8, -153.8] },
      { a: [77.0, 33.5, 138.0], b: [0, -164.2, -164.2] },
      { a: [70.8, 38.2, 127.5], b: [0, -171.0, -171.0] },
    ];
    const eul = (e: number[]) => ({ roll_deg: e[0], pitch_deg: e[1], yaw_deg: e[2], wx_rad_s: 0, wy_rad_s: 0, wz_rad_s: 0, radius_m: 7e6, speed_m_s: 1, a_m: 7e6 });
    const a = series(3, (t) => eul(rows[t / 0.5].a));
    const b = series(3, (t) => eul(rows[t / 0.5].b));
    const d = differences(a, b);
    // canonical: (0, -153.8, -153.8) is (180, -26.2, 26.2)
    expect(d.pitch_deg).toEqual([-51.3, -49.3, -47.2].map((x) => expect.closeTo(x, 6)));
    expect(maxAbs(d.pitch_deg)).toBeLessThan(60);
    for (const c of ["roll_deg", "pitch_deg", "yaw_deg"]) {
      const y = d[c].filter((v) => v !== null);
      for (let k = 1; k < y.length; k++) expect(Math.abs(y[k] - y[k - 1])).toBeLessThan(180);
    }
    expect(canonicalEuler(0, -171, -171)).toEqual([-180, -9, 9].map((x) => expect.closeTo(x, 9)));
    expect(canonicalEuler(10, 100, 20)).toEqual([-170, 80, -160].map((x) => expect.closeTo(x, 9)));
  });
  it("puts a gap where a difference crosses ±180°", () => {
    const yaw = [170, 178, -178, -170];
    const a = series(4, () => ({ roll_deg: 0, pitch_deg: 0, yaw_deg: 0, wx_rad_s: 0, wy_rad_s: 0, wz_rad_s: 0, radius_m: 1, speed_m_s: 1, a_m: 1 }));
    const b = series(4, (t) => ({ roll_deg: 0, pitch_deg: 0, yaw_deg: yaw[t / 0.5], wx_rad_s: 0, wy_rad_s: 0, wz_rad_s: 0, radius_m: 1, speed_m_s: 1, a_m: 1 }));
    expect(differences(a, b).yaw_deg).toEqual([170, 178, null, -170]);
  });
  it("the rotation between two attitudes", () => {
    const s = Math.SQRT1_2;
    expect(rotationBetweenDeg([1, 0, 0, 0], [s, 0, 0, s])).toBeCloseTo(90, 9);
    expect(rotationBetweenDeg([1, 0, 0, 0], [-1, 0, 0, 0])).toBeCloseTo(0, 6);
    const q = (w: number, z: number) => ({ qw: w, qx: 0, qy: 0, qz: z, roll_deg: 0, pitch_deg: 0, yaw_deg: 0, wx_rad_s: 0, wy_rad_s: 0, wz_rad_s: 0, radius_m: 1, speed_m_s: 1, a_m: 1 });
    const d = differences(series(2, () => q(1, 0)), series(2, () => q(s, s)));
    expect(d.attitude_deg).toEqual([expect.closeTo(90, 9), expect.closeTo(90, 9)]);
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

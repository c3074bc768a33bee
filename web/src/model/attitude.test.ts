import { describe, expect, it } from "vitest";
import { angleBetween, eulerToQuat, lvlhAxes, qLvlhFromBody, qLvlhFromEci, qmul, qrotate, quatToEuler, slerp, type Quat, type Vec3 } from "./attitude";

const close = (a: number[], b: number[], tol = 1e-9) => a.forEach((x, k) => expect(x).toBeCloseTo(b[k], -Math.log10(tol)));

describe("3-2-1 angles (docs/conventions.md, Attitude)", () => {
  it.each([
    [0, 0, 0],
    [30, -20, 10],
    [-170, 45, 120],
    [90, -60, -45],
  ])("yaw %f pitch %f roll %f round-trip", (y, p, r) => {
    close(quatToEuler(eulerToQuat(y, p, r)), [y, p, r], 1e-9);
  });
  it("matches C = R1(φ) R2(θ) R3(ψ): a pure yaw turns body x toward reference y", () => {
    const q = eulerToQuat(90, 0, 0);
    close(qrotate(q, [1, 0, 0]), [0, 1, 0]);
  });
  it("stays finite at pitch 90° (roll reported 0)", () => {
    const e = quatToEuler(eulerToQuat(40, 90, 0));
    expect(e.every(Number.isFinite)).toBe(true);
    expect(e[1]).toBeCloseTo(90, 6);
    expect(e[2]).toBe(0);
  });
});

describe("LVLH (docs/conventions.md, Frames)", () => {
  const r: Vec3 = [7378137, 0, 0];
  const v: Vec3 = [0, 7350.14, 0];
  it("x along track, y against the orbit normal, z to Earth", () => {
    const [x, y, z] = lvlhAxes(r, v);
    close(x, [0, 1, 0]);
    close(y, [0, 0, -1]);
    close(z, [-1, 0, 0]);
  });
  it("q_lvlh_from_eci maps the ECI velocity direction to LVLH x", () => {
    close(qrotate(qLvlhFromEci(r, v), [0, 1, 0]), [1, 0, 0]);
  });
  it("a body aligned with LVLH has the identity relative to LVLH", () => {
    // q_eci_from_b = q_eci_from_lvlh = conj(q_lvlh_from_eci)
    const q = qLvlhFromEci(r, v);
    const qEciFromB: Quat = [q[0], -q[1], -q[2], -q[3]];
    close(qLvlhFromBody(r, v, qEciFromB), [1, 0, 0, 0]);
    const turned = qmul(qEciFromB, eulerToQuat(10, -5, 3));
    close(quatToEuler(qLvlhFromBody(r, v, turned)), [10, -5, 3], 1e-9);
  });
});

describe("slerp", () => {
  it("goes halfway along the shortest arc", () => {
    const a = eulerToQuat(0, 0, 0);
    const b = eulerToQuat(80, 0, 0);
    expect(angleBetween(a, slerp(a, b, 0.5))).toBeCloseTo(40, 9);
    const negB: Quat = [-b[0], -b[1], -b[2], -b[3]];
    expect(angleBetween(a, slerp(a, negB, 0.25))).toBeCloseTo(20, 9);
  });
});

import { describe, expect, it } from "vitest";
import { cube8, firingIds, torque } from "./layout";

describe("cube8 (docs/conventions.md)", () => {
  const F = 1;
  const [a, b, c] = [0.05, 0.05, 0.05];
  const table: [number, number[]][] = [
    [1, [0, -c * F, -b * F]],
    [2, [0, c * F, b * F]],
    [3, [-b * F, -a * F, 0]],
    [4, [-b * F, a * F, 0]],
    [5, [0, c * F, -b * F]],
    [6, [0, -c * F, b * F]],
    [7, [b * F, a * F, 0]],
    [8, [b * F, -a * F, 0]],
  ];
  it.each(table)("thruster %i has the table's torque", (id, expected) => {
    const th = cube8([0.1, 0.1, 0.1])[id - 1];
    torque(th, F).forEach((x, k) => expect(x).toBeCloseTo(expected[k], 12));
  });
  it("scales positions with the box", () => {
    expect(cube8([0.2, 0.1, 0.3])[0].position).toEqual([-0.1, 0.05, -0.15]);
  });
  it("1 + 2 give no torque and twice the force along +x", () => {
    const [t1, t2] = cube8([0.1, 0.1, 0.1]);
    const sum = torque(t1, 1).map((x, k) => x + torque(t2, 1)[k]);
    sum.forEach((x) => expect(x).toBeCloseTo(0, 12));
    expect(t1.direction[0] + t2.direction[0]).toBe(2);
  });
});

describe("firingIds", () => {
  it("reads bit k-1 as thruster k", () => {
    expect(firingIds(0)).toEqual([]);
    expect(firingIds(1)).toEqual([1]);
    expect(firingIds(0b10100001)).toEqual([1, 6, 8]);
  });
});

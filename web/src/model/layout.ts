// The thesis's eight corner thrusters (`cube8`, docs/conventions.md), scaled to the box.

export type Vec3 = [number, number, number];

export interface Thruster {
  id: number;
  /** position from the centre of mass, body axes, m */
  position: Vec3;
  /** unit direction of the force on the vehicle, body axes */
  direction: Vec3;
}

// signs of the position in half-edges (a, b, c) and the force direction, thrusters 1..8
const CUBE8: [Vec3, Vec3][] = [
  [[-1, +1, -1], [+1, 0, 0]],
  [[-1, -1, +1], [+1, 0, 0]],
  [[-1, +1, +1], [0, 0, -1]],
  [[-1, -1, -1], [0, 0, +1]],
  [[+1, -1, -1], [-1, 0, 0]],
  [[+1, +1, +1], [-1, 0, 0]],
  [[+1, -1, +1], [0, 0, -1]],
  [[+1, +1, -1], [0, 0, +1]],
];

export const THRUSTER_IDS = [1, 2, 3, 4, 5, 6, 7, 8];

export function cube8(size: Vec3): Thruster[] {
  const half = size.map((s) => s / 2) as Vec3;
  return CUBE8.map(([sign, dir], k) => ({
    id: k + 1,
    position: [sign[0] * half[0], sign[1] * half[1], sign[2] * half[2]],
    direction: [...dir] as Vec3,
  }));
}

export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** torque p × F of one thruster at thrust F, N·m, body axes */
export function torque(t: Thruster, thrustN: number): Vec3 {
  return cross(t.position, t.direction.map((d) => d * thrustN) as Vec3);
}

/** thrusters firing according to the `thrusters_on` mask (bit k−1 is thruster k) */
export function firingIds(mask: number): number[] {
  const out: number[] = [];
  for (let k = 1; k <= 32; k++) if (Math.floor(mask / 2 ** (k - 1)) % 2 === 1) out.push(k);
  return out;
}

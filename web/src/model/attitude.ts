// Quaternion and frame math for the views (docs/conventions.md, Frames and Attitude): scalar-first Hamilton quaternions,
// q_a_from_b rotates body vectors into frame a: v_a = q ⊗ v_b ⊗ q*.

export type Quat = [number, number, number, number];
export type Vec3 = [number, number, number];

const DEG = Math.PI / 180;

export function qmul(a: Quat, b: Quat): Quat {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [
    aw * bw - ax * bx - ay * by - az * bz,
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
  ];
}

export const qconj = (q: Quat): Quat => [q[0], -q[1], -q[2], -q[3]];

export function qnormalize(q: Quat): Quat {
  const n = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
  return [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
}

export function qrotate(q: Quat, v: Vec3): Vec3 {
  const r = qmul(qmul(q, [0, v[0], v[1], v[2]]), qconj(q));
  return [r[1], r[2], r[3]];
}

/** the rotation matrix M of q (v_a = M v_b), rows */
export function quatToMatrix(q: Quat): number[][] {
  const [w, x, y, z] = qnormalize(q);
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

/** the quaternion of a rotation matrix M (v_a = M v_b), Shepperd's method; w >= 0 */
export function matrixToQuat(m: number[][]): Quat {
  const tr = m[0][0] + m[1][1] + m[2][2];
  let q: Quat;
  if (tr > 0) {
    const s = Math.sqrt(tr + 1) * 2;
    q = [0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s];
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const s = Math.sqrt(1 + m[0][0] - m[1][1] - m[2][2]) * 2;
    q = [(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s];
  } else if (m[1][1] > m[2][2]) {
    const s = Math.sqrt(1 + m[1][1] - m[0][0] - m[2][2]) * 2;
    q = [(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s];
  } else {
    const s = Math.sqrt(1 + m[2][2] - m[0][0] - m[1][1]) * 2;
    q = [(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s];
  }
  q = qnormalize(q);
  return q[0] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
}

const norm = (v: Vec3) => Math.hypot(v[0], v[1], v[2]);
const scale = (v: Vec3, s: number): Vec3 => [v[0] * s, v[1] * s, v[2] * s];
export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/** LVLH axes in ECI (docs/conventions.md): z toward Earth, y against the orbit normal, x = y × z */
export function lvlhAxes(r: Vec3, v: Vec3): [Vec3, Vec3, Vec3] {
  const z = scale(r, -1 / norm(r));
  const h = cross(r, v);
  const y = scale(h, -1 / norm(h));
  return [cross(y, z), y, z];
}

/** q_lvlh_from_eci: the rows of C_lvlh←eci are the LVLH axes in ECI */
export function qLvlhFromEci(r: Vec3, v: Vec3): Quat {
  return matrixToQuat(lvlhAxes(r, v));
}

/** the body's orientation relative to LVLH from the ECI state and q_eci_from_b */
export function qLvlhFromBody(r: Vec3, v: Vec3, qEciFromBody: Quat): Quat {
  const q = qnormalize(qmul(qLvlhFromEci(r, v), qEciFromBody));
  return q[0] < 0 ? [-q[0], -q[1], -q[2], -q[3]] : q;
}

/** q_ref_from_b of 3-2-1 angles (yaw ψ, pitch θ, roll φ), degrees: C_b←ref = R1(φ) R2(θ) R3(ψ) */
export function eulerToQuat(yawDeg: number, pitchDeg: number, rollDeg: number): Quat {
  const h = (a: number) => (a * DEG) / 2;
  const qz: Quat = [Math.cos(h(yawDeg)), 0, 0, Math.sin(h(yawDeg))];
  const qy: Quat = [Math.cos(h(pitchDeg)), 0, Math.sin(h(pitchDeg)), 0];
  const qx: Quat = [Math.cos(h(rollDeg)), Math.sin(h(rollDeg)), 0, 0];
  return qmul(qmul(qz, qy), qx);
}

/** 3-2-1 angles [yaw, pitch, roll] in degrees of q_ref_from_b (docs/conventions.md's extraction) */
export function quatToEuler(q: Quat): [number, number, number] {
  const m = quatToMatrix(q); // M = C_ref←b, so C_b←ref[i][j] = m[j][i]
  const c02 = m[2][0];
  const pitch = -Math.asin(Math.max(-1, Math.min(1, c02)));
  if (Math.abs(c02) > 1 - 1e-12) {
    // gimbal lock: roll reported 0, the rest folded into yaw
    const yaw = Math.atan2(-m[0][1], m[1][1]);
    return [yaw / DEG, pitch / DEG, 0];
  }
  const yaw = Math.atan2(m[1][0], m[0][0]);
  const roll = Math.atan2(m[2][1], m[2][2]);
  return [yaw / DEG, pitch / DEG, roll / DEG];
}

/** shortest-path spherical interpolation */
export function slerp(a: Quat, b: Quat, t: number): Quat {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  let bb = b;
  if (d < 0) {
    d = -d;
    bb = [-b[0], -b[1], -b[2], -b[3]];
  }
  if (d > 0.9995) {
    return qnormalize([
      a[0] + t * (bb[0] - a[0]),
      a[1] + t * (bb[1] - a[1]),
      a[2] + t * (bb[2] - a[2]),
      a[3] + t * (bb[3] - a[3]),
    ]);
  }
  const th = Math.acos(d);
  const s = Math.sin(th);
  const wa = Math.sin((1 - t) * th) / s;
  const wb = Math.sin(t * th) / s;
  return [wa * a[0] + wb * bb[0], wa * a[1] + wb * bb[1], wa * a[2] + wb * bb[2], wa * a[3] + wb * bb[3]];
}

/** angle between two orientations, degrees */
export function angleBetween(a: Quat, b: Quat): number {
  const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return (2 * Math.acos(Math.min(1, d))) / DEG;
}

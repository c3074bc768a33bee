/* The yardstick of the day benchmark: the day scenario's equations (point mass + J2 +
 * gravity-gradient torque + the pulses' torque + quaternion kinematics) in a careful C loop,
 * fixed RK4 at 0.1 s, as fast as we know how to write it:
 *  - the right-hand side is inlined into the stepper (always_inline, restrict pointers);
 *  - every division that can be is hoisted: inertia ratios and inverses are constants, the
 *    unit quaternion's rotation uses the factor 2 (no 2/|q|^2), and 1/|r| comes from sqrt(r^2)
 *    and 1/r^2 computed side by side; one division and two roots per evaluation remain;
 *  - the pulse schedule is an integer phase counter (no fmod, no floating time test);
 *  - no output, no segments, no checks of any kind.
 * It computes what impulso computes for the day scenario (docs: benches/README.md), from the
 * same initial state, and prints the final position so that the two can be checked to agree.
 * Built -O3 twice by `make bench`: generic x86-64 and -march=native.
 *   cc -O3 -o target/plain_loop benches/plain_loop.c -lm && target/plain_loop [runs] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define N 13
#define INLINE static inline __attribute__((always_inline))

static const double MU = 3.986004418e14, RE = 6378137.0, J2 = 1.08262668e-3;
/* 3U box, 4 kg, 0.1 x 0.1 x 0.34 m: principal moments m/12 (y^2+z^2), ... */
#define MASS 4.0
#define SX 0.1
#define SY 0.1
#define SZ 0.34

typedef struct {
    double mu, c2, mu3;  /* mu, -3/2 J2 mu R^2, 3 mu */
    double ratio[3];     /* (Iz-Iy)/Ix, (Ix-Iz)/Iy, (Iy-Ix)/Iz */
} Model;

INLINE void rhs(const Model *restrict m, const double *restrict y, const double *restrict alpha, double *restrict dy) {
    const double x = y[0], yy = y[1], z = y[2];
    const double r2 = x * x + yy * yy + z * z;
    const double r = sqrt(r2), ir2 = 1.0 / r2; /* independent: they overlap */
    const double ir = r * ir2, ir3 = ir * ir2;
    /* point mass + J2 (Vallado eq. 8-30) */
    const double k = m->c2 * ir2 * ir3, s2 = z * z * ir2;
    const double fxy = k * (1.0 - 5.0 * s2) - m->mu * ir3;
    /* r in body axes: r - 2w (qv x r) + 2 qv x (qv x r) */
    const double qw = y[6], qx = y[7], qy = y[8], qz = y[9];
    const double tx = qy * z - qz * yy, ty = qz * x - qx * z, tz = qx * yy - qy * x;
    const double ux = qy * tz - qz * ty, uy = qz * tx - qx * tz, uz = qx * ty - qy * tx;
    const double bx = x + 2.0 * (ux - qw * tx), by = yy + 2.0 * (uy - qw * ty), bz = z + 2.0 * (uz - qw * tz);
    const double g = m->mu3 * ir2 * ir2 * ir;
    const double wx = y[10], wy = y[11], wz = y[12];
    dy[0] = y[3];
    dy[1] = y[4];
    dy[2] = y[5];
    dy[3] = fxy * x;
    dy[4] = fxy * yy;
    dy[5] = (fxy + 2.0 * k) * z;
    dy[6] = 0.5 * (-qx * wx - qy * wy - qz * wz);
    dy[7] = 0.5 * (qw * wx + qy * wz - qz * wy);
    dy[8] = 0.5 * (qw * wy - qx * wz + qz * wx);
    dy[9] = 0.5 * (qw * wz + qx * wy - qy * wx);
    dy[10] = m->ratio[0] * (g * by * bz - wy * wz) + alpha[0];
    dy[11] = m->ratio[1] * (g * bx * bz - wx * wz) + alpha[1];
    dy[12] = m->ratio[2] * (g * bx * by - wx * wy) + alpha[2];
}

/* Shepperd's method: the quaternion (w, x, y, z) of a rotation matrix c[row][col]. */
static void quat_from_dcm(double c[3][3], double q[4]) {
    double tr = c[0][0] + c[1][1] + c[2][2];
    if (tr > 0) {
        double s = 2.0 * sqrt(1.0 + tr);
        q[0] = 0.25 * s;
        q[1] = (c[2][1] - c[1][2]) / s;
        q[2] = (c[0][2] - c[2][0]) / s;
        q[3] = (c[1][0] - c[0][1]) / s;
    } else if (c[0][0] > c[1][1] && c[0][0] > c[2][2]) {
        double s = 2.0 * sqrt(1.0 + c[0][0] - c[1][1] - c[2][2]);
        q[0] = (c[2][1] - c[1][2]) / s;
        q[1] = 0.25 * s;
        q[2] = (c[0][1] + c[1][0]) / s;
        q[3] = (c[0][2] + c[2][0]) / s;
    } else if (c[1][1] > c[2][2]) {
        double s = 2.0 * sqrt(1.0 + c[1][1] - c[0][0] - c[2][2]);
        q[0] = (c[0][2] - c[2][0]) / s;
        q[1] = (c[0][1] + c[1][0]) / s;
        q[2] = 0.25 * s;
        q[3] = (c[1][2] + c[2][1]) / s;
    } else {
        double s = 2.0 * sqrt(1.0 + c[2][2] - c[0][0] - c[1][1]);
        q[0] = (c[1][0] - c[0][1]) / s;
        q[1] = (c[0][2] + c[2][0]) / s;
        q[2] = (c[1][2] + c[2][1]) / s;
        q[3] = 0.25 * s;
    }
}

static double run(const Model *m, const double alpha_on[3], double y[N]) {
    /* Circular 500 km at 51.6 deg, at the ascending node; body axes on LVLH, zero inertial rate. */
    const double r0 = RE + 500e3, v0 = sqrt(MU / r0), inc = 51.6 * M_PI / 180;
    const double ci = cos(inc), si = sin(inc);
    /* columns: body x along v, body y along -h, body z toward the centre */
    double c[3][3] = {{0, 0, -1}, {ci, si, 0}, {si, -ci, 0}}, q[4];
    quat_from_dcm(c, q);
    const double y0[N] = {r0, 0, 0, 0, v0 * ci, v0 * si, q[0], q[1], q[2], q[3], 0, 0, 0};
    for (int i = 0; i < N; i++) y[i] = y0[i];

    const double h = 0.1, h2 = 0.5 * h, h6 = h / 6.0, h3 = h / 3.0;
    const double zero[3] = {0, 0, 0}, neg[3] = {-alpha_on[0], -alpha_on[1], -alpha_on[2]};
    const long steps = 864000;
    double k1[N], k2[N], k3[N], k4[N], t[N];
    struct timespec a, b;
    /* CPU time of this thread: what the loop costs, not what other processes took. */
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
    /* Thrusters 1+6 push a pitch couple for 5 steps every 6000; 2+5 undo it 600 steps later. */
    long phase = 0;
    for (long n = 0; n < steps; n++) {
        const double *alpha = phase < 5 ? neg : (phase >= 600 && phase < 605) ? alpha_on : zero;
        if (++phase == 6000) phase = 0;
        rhs(m, y, alpha, k1);
        for (int i = 0; i < N; i++) t[i] = y[i] + h2 * k1[i];
        rhs(m, t, alpha, k2);
        for (int i = 0; i < N; i++) t[i] = y[i] + h2 * k2[i];
        rhs(m, t, alpha, k3);
        for (int i = 0; i < N; i++) t[i] = y[i] + h * k3[i];
        rhs(m, t, alpha, k4);
        for (int i = 0; i < N; i++) y[i] += h6 * (k1[i] + k4[i]) + h3 * (k2[i] + k3[i]);
        const double inv = 1.0 / sqrt(y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]);
        for (int i = 6; i < 10; i++) y[i] *= inv;
    }
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
    return ((b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec)) / steps;
}

int main(int argc, char **argv) {
    int runs = argc > 1 ? atoi(argv[1]) : 5;
    const double ix = MASS / 12 * (SY * SY + SZ * SZ), iy = MASS / 12 * (SX * SX + SZ * SZ), iz = MASS / 12 * (SX * SX + SY * SY);
    const Model m = {MU, -1.5 * J2 * MU * RE * RE, 3.0 * MU, {(iz - iy) / ix, (ix - iz) / iy, (iy - ix) / iz}};
    /* 2+5 (and, negated, 1+6): 2 x 0.01 N at the half-length 0.17 m, about body y */
    const double alpha_on[3] = {0.0, 2.0 * 0.5 * SZ * 0.01 / iy, 0.0};
    double y[N], best = INFINITY;
    for (int k = 0; k < runs; k++) {
        double per_step = run(&m, alpha_on, y);
        if (per_step < best) best = per_step;
    }
    printf("plain C loop: 864000 RK4 steps, best of %d: %.2f ns/step (thread CPU time), final r_eci %.6f %.6f %.6f m\n", runs, best * 1e9,
           y[0], y[1], y[2]);
    return 0;
}

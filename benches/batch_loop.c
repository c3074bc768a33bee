/* The yardstick of the batch benchmark: many copies of the day scenario (benches/README.md),
 * one orbit each, in a careful C batch loop of the same equations as benches/plain_loop.c
 * (point mass + J2 + gravity-gradient torque + the pulses' torque + quaternion kinematics),
 * fixed RK4 at 0.1 s, laid out as impulso's lanes are (structure of arrays: each state
 * component of a block of BLOCK satellites in one array), so that each loop over a block's
 * satellites is vector code:
 *  - the right-hand side is one loop over the block's satellites, the stage combinations loops
 *    over components and satellites; restrict pointers, no calls (-fno-math-errno lets sqrt be
 *    an instruction, which changes no result);
 *  - the divisions that can be are hoisted as in plain_loop.c (inertia ratios per satellite,
 *    the unit quaternion's factor 2, 1/|r| from sqrt(r^2) and 1/r^2 side by side);
 *  - the inertia ratios and the pulses' angular accelerations are per satellite (a campaign's
 *    samples differ there), the field's constants are shared;
 *  - the pulse schedule is an integer phase counter; no output, no segments, no checks.
 * One thread: the blocks in turn, thread CPU time. Several: OpenMP over the blocks, wall time.
 *   cc -O3 -fno-math-errno -fopenmp -o target/batch_loop benches/batch_loop.c -lm
 *   target/batch_loop [runs] [threads]
 * Prints ns per satellite-step and satellite 0's final position (to check it against impulso). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#define N 13
#ifndef BLOCK
#define BLOCK 16
#endif
#define SATS 1024
#define BLOCKS (SATS / BLOCK)
#define STEPS 56770L /* 5677 s: one orbit at 500 km (5676.98 s), a whole number of steps */

static const double MU = 3.986004418e14, RE = 6378137.0, J2 = 1.08262668e-3;
#define MASS 4.0
#define SX 0.1
#define SY 0.1
#define SZ 0.34

typedef double lanes[BLOCK];

typedef struct {
    lanes y[N];
    lanes ratio[3];           /* (Iz-Iy)/Ix, (Ix-Iz)/Iy, (Iy-Ix)/Iz */
    lanes alpha_on[3], alpha_off[3], zero[3];
} Block;

static void rhs(const lanes *restrict y, const lanes *restrict ratio, const lanes *restrict alpha, lanes *restrict dy) {
    const double mu = MU, c2 = -1.5 * J2 * MU * RE * RE, mu3 = 3.0 * MU;
    for (int l = 0; l < BLOCK; l++) {
        const double x = y[0][l], yy = y[1][l], z = y[2][l];
        const double r2 = x * x + yy * yy + z * z;
        const double r = sqrt(r2), ir2 = 1.0 / r2;
        const double ir = r * ir2, ir3 = ir * ir2;
        const double k = c2 * ir2 * ir3, s2 = z * z * ir2;
        const double fxy = k * (1.0 - 5.0 * s2) - mu * ir3;
        const double qw = y[6][l], qx = y[7][l], qy = y[8][l], qz = y[9][l];
        const double tx = qy * z - qz * yy, ty = qz * x - qx * z, tz = qx * yy - qy * x;
        const double ux = qy * tz - qz * ty, uy = qz * tx - qx * tz, uz = qx * ty - qy * tx;
        const double bx = x + 2.0 * (ux - qw * tx), by = yy + 2.0 * (uy - qw * ty), bz = z + 2.0 * (uz - qw * tz);
        const double g = mu3 * ir2 * ir2 * ir;
        const double wx = y[10][l], wy = y[11][l], wz = y[12][l];
        dy[0][l] = y[3][l];
        dy[1][l] = y[4][l];
        dy[2][l] = y[5][l];
        dy[3][l] = fxy * x;
        dy[4][l] = fxy * yy;
        dy[5][l] = (fxy + 2.0 * k) * z;
        dy[6][l] = 0.5 * (-qx * wx - qy * wy - qz * wz);
        dy[7][l] = 0.5 * (qw * wx + qy * wz - qz * wy);
        dy[8][l] = 0.5 * (qw * wy - qx * wz + qz * wx);
        dy[9][l] = 0.5 * (qw * wz + qx * wy - qy * wx);
        dy[10][l] = ratio[0][l] * (g * by * bz - wy * wz) + alpha[0][l];
        dy[11][l] = ratio[1][l] * (g * bx * bz - wx * wz) + alpha[1][l];
        dy[12][l] = ratio[2][l] * (g * bx * by - wx * wy) + alpha[2][l];
    }
}

static inline void stage(lanes *restrict t, const lanes *restrict y, double c, const lanes *restrict k) {
    for (int i = 0; i < N; i++)
        for (int l = 0; l < BLOCK; l++) t[i][l] = y[i][l] + c * k[i][l];
}

/* One block through the orbit. */
static void run_block(Block *restrict b) {
    const double h = 0.1, h2 = 0.5 * h, h6 = h / 6.0, h3 = h / 3.0;
    lanes k1[N], k2[N], k3[N], k4[N], t[N];
    lanes *restrict y = b->y;
    long phase = 0;
    for (long n = 0; n < STEPS; n++) {
        const lanes *alpha = phase < 5 ? b->alpha_off : (phase >= 600 && phase < 605) ? b->alpha_on : b->zero;
        if (++phase == 6000) phase = 0;
        rhs(y, b->ratio, alpha, k1);
        stage(t, y, h2, k1);
        rhs(t, b->ratio, alpha, k2);
        stage(t, y, h2, k2);
        rhs(t, b->ratio, alpha, k3);
        stage(t, y, h, k3);
        rhs(t, b->ratio, alpha, k4);
        for (int i = 0; i < N; i++)
            for (int l = 0; l < BLOCK; l++) y[i][l] += h6 * (k1[i][l] + k4[i][l]) + h3 * (k2[i][l] + k3[i][l]);
        for (int l = 0; l < BLOCK; l++) {
            const double inv = 1.0 / sqrt(y[6][l] * y[6][l] + y[7][l] * y[7][l] + y[8][l] * y[8][l] + y[9][l] * y[9][l]);
            for (int i = 6; i < 10; i++) y[i][l] *= inv;
        }
    }
}

/* Shepperd's method, as in plain_loop.c: the quaternion (w, x, y, z) of c[row][col]. */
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

/* Every satellite at the day scenario's start (circular 500 km, 51.6 deg, ascending node,
 * LVLH attitude, zero inertial rate). */
static void start(Block *blocks) {
    const double r0 = RE + 500e3, v0 = sqrt(MU / r0), inc = 51.6 * M_PI / 180;
    const double ci = cos(inc), si = sin(inc);
    double c[3][3] = {{0, 0, -1}, {ci, si, 0}, {si, -ci, 0}}, q[4];
    quat_from_dcm(c, q);
    const double y0[N] = {r0, 0, 0, 0, v0 * ci, v0 * si, q[0], q[1], q[2], q[3], 0, 0, 0};
    const double ix = MASS / 12 * (SY * SY + SZ * SZ), iy = MASS / 12 * (SX * SX + SZ * SZ), iz = MASS / 12 * (SX * SX + SY * SY);
    const double ratio[3] = {(iz - iy) / ix, (ix - iz) / iy, (iy - ix) / iz};
    /* 2+5 (and, negated, 1+6): 2 x 0.01 N at the half-length 0.17 m, about body y */
    const double alpha_on[3] = {0.0, 2.0 * 0.5 * SZ * 0.01 / iy, 0.0};
    for (int b = 0; b < BLOCKS; b++)
        for (int l = 0; l < BLOCK; l++) {
            for (int i = 0; i < N; i++) blocks[b].y[i][l] = y0[i];
            for (int i = 0; i < 3; i++) {
                blocks[b].ratio[i][l] = ratio[i];
                blocks[b].alpha_on[i][l] = alpha_on[i];
                blocks[b].alpha_off[i][l] = -alpha_on[i];
                blocks[b].zero[i][l] = 0.0;
            }
        }
}

static double seconds(clockid_t clock) {
    struct timespec ts;
    clock_gettime(clock, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv) {
    int runs = argc > 1 ? atoi(argv[1]) : 3, threads = argc > 2 ? atoi(argv[2]) : 2;
    Block *blocks = aligned_alloc(64, sizeof(Block) * BLOCKS);
    if (!blocks) return 1;
    double one = INFINITY, many = INFINITY, many_cpu = INFINITY;
    for (int k = 0; k < runs; k++) {
        start(blocks);
        double a = seconds(CLOCK_THREAD_CPUTIME_ID);
        for (int b = 0; b < BLOCKS; b++) run_block(&blocks[b]);
        double t = seconds(CLOCK_THREAD_CPUTIME_ID) - a;
        if (t < one) one = t;
        start(blocks);
        a = seconds(CLOCK_MONOTONIC);
        double c = seconds(CLOCK_PROCESS_CPUTIME_ID);
#pragma omp parallel for schedule(static) num_threads(threads)
        for (int b = 0; b < BLOCKS; b++) run_block(&blocks[b]);
        t = seconds(CLOCK_MONOTONIC) - a;
        c = seconds(CLOCK_PROCESS_CPUTIME_ID) - c;
        if (t < many) many = t;
        if (c < many_cpu) many_cpu = c;
    }
    const double per = 1e9 / ((double)SATS * STEPS);
    /* The threads' CPU time beside the wall time: on a shared machine the wall time is what the
     * cores were free for, the CPU time what the loop cost them. */
    printf("C batch loop (block %d): %d satellites x %ld RK4 steps, best of %d: 1 thread %.2f ns/satellite-step (thread CPU time), "
           "%d threads %.2f ns/satellite-step (wall; CPU time of the threads %.2f), final r_eci %.6f %.6f %.6f m\n",
           BLOCK, SATS, STEPS, runs, one * per, threads, many * per, many_cpu * per, blocks[0].y[0][0], blocks[0].y[1][0],
           blocks[0].y[2][0]);
    free(blocks);
    return 0;
}

/* The yardstick of the day benchmark: a plain C loop of the reference equations (point mass +
 * J2 + gravity-gradient torque + body-fixed thrust + quaternion kinematics + drag-free), fixed
 * RK4, no segments, no output, no error checks. What a home-made script at its fastest does;
 * impulso must stay within 1.3x of it while doing everything a real run needs.
 * Build and run: cc -O2 -o /tmp/plain_loop benches/plain_loop.c -lm && /tmp/plain_loop */
#include <math.h>
#include <stdio.h>
#include <time.h>

#define N 14
static const double MU = 3.986004418e14, RE = 6378137.0, J2 = 1.08262668e-3;
static double I[3] = {0.0418667, 0.0418667, 0.00666667}; /* 3U box, 4 kg */
static double F_b[3], T_b[3];

static void rhs(const double *y, double *dy) {
    double x = y[0], yy = y[1], z = y[2];
    double r2 = x * x + yy * yy + z * z, r = sqrt(r2), ir = 1.0 / r, ir2 = ir * ir, ir3 = ir2 * ir;
    double qw = y[6], qx = y[7], qy = y[8], qz = y[9], wx = y[10], wy = y[11], wz = y[12], m = y[13];
    /* rotation body -> eci */
    double s = 2.0 / (qw * qw + qx * qx + qy * qy + qz * qz);
    double R[9] = {1 - s * (qy * qy + qz * qz), s * (qx * qy - qw * qz), s * (qx * qz + qw * qy),
                   s * (qx * qy + qw * qz), 1 - s * (qx * qx + qz * qz), s * (qy * qz - qw * qx),
                   s * (qx * qz - qw * qy), s * (qy * qz + qw * qx), 1 - s * (qx * qx + qy * qy)};
    double zr2 = z * z * ir2, k = -1.5 * J2 * MU * RE * RE * ir2 * ir3;
    double ax = -MU * ir3 * x + k * x * (1 - 5 * zr2);
    double ay = -MU * ir3 * yy + k * yy * (1 - 5 * zr2);
    double az = -MU * ir3 * z + k * z * (3 - 5 * zr2);
    ax += (R[0] * F_b[0] + R[1] * F_b[1] + R[2] * F_b[2]) / m;
    ay += (R[3] * F_b[0] + R[4] * F_b[1] + R[5] * F_b[2]) / m;
    az += (R[6] * F_b[0] + R[7] * F_b[1] + R[8] * F_b[2]) / m;
    /* gravity gradient */
    double rb0 = R[0] * x + R[3] * yy + R[6] * z, rb1 = R[1] * x + R[4] * yy + R[7] * z, rb2 = R[2] * x + R[5] * yy + R[8] * z;
    double g = 3 * MU * ir3 * ir2;
    double tx = T_b[0] + g * rb1 * rb2 * (I[2] - I[1]);
    double ty = T_b[1] + g * rb0 * rb2 * (I[0] - I[2]);
    double tz = T_b[2] + g * rb0 * rb1 * (I[1] - I[0]);
    dy[0] = y[3]; dy[1] = y[4]; dy[2] = y[5]; dy[3] = ax; dy[4] = ay; dy[5] = az;
    dy[6] = 0.5 * (-qx * wx - qy * wy - qz * wz);
    dy[7] = 0.5 * (qw * wx + qy * wz - qz * wy);
    dy[8] = 0.5 * (qw * wy - qx * wz + qz * wx);
    dy[9] = 0.5 * (qw * wz + qx * wy - qy * wx);
    dy[10] = (tx - (I[2] - I[1]) * wy * wz) / I[0];
    dy[11] = (ty - (I[0] - I[2]) * wx * wz) / I[1];
    dy[12] = (tz - (I[1] - I[0]) * wx * wy) / I[2];
    dy[13] = 0.0;
}

int main(void) {
    double r0 = RE + 500e3, v0 = sqrt(MU / r0), inc = 51.6 * M_PI / 180;
    double y[N] = {r0, 0, 0, 0, v0 * cos(inc), v0 * sin(inc), 1, 0, 0, 0, 0, 0, 0, 4.0};
    double k1[N], k2[N], k3[N], k4[N], t1[N], h = 0.1;
    long steps = 864000;
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    for (long n = 0; n < steps; n++) {
        double t = n * h, phase = fmod(t, 600.0);
        /* 1+6 on for 0.5 s every 600 s, 2+5 60 s later: a pure pitch couple of 0.01 N */
        T_b[1] = (phase < 0.5) ? -2 * 0.17 * 0.01 : (phase >= 60 && phase < 60.5) ? 2 * 0.17 * 0.01 : 0.0;
        rhs(y, k1);
        for (int i = 0; i < N; i++) t1[i] = y[i] + 0.5 * h * k1[i];
        rhs(t1, k2);
        for (int i = 0; i < N; i++) t1[i] = y[i] + 0.5 * h * k2[i];
        rhs(t1, k3);
        for (int i = 0; i < N; i++) t1[i] = y[i] + h * k3[i];
        rhs(t1, k4);
        for (int i = 0; i < N; i++) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        double qn = sqrt(y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]);
        for (int i = 6; i < 10; i++) y[i] /= qn;
    }
    clock_gettime(CLOCK_MONOTONIC, &b);
    double wall = (b.tv_sec - a.tv_sec) + 1e-9 * (b.tv_nsec - a.tv_nsec);
    printf("plain C loop: %ld RK4 steps in %.3f s, %.1f ns/step (final radius %.3f m)\n", steps, wall, wall * 1e9 / steps,
           sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]));
    return 0;
}

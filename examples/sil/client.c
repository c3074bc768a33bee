/* A flight software for `impulso sil`, in plain C99 and POSIX sockets (docs/sil.md).
 *
 *     cc -std=c99 -O2 -o sil_client examples/sil/client.c -lm
 *     impulso sil scenario.yaml --listen tcp://127.0.0.1:5555 &
 *     ./sil_client 127.0.0.1 5555
 *
 * Its law damps the body rate with any layout: each valve opens in proportion to how much its
 * torque opposes the measured rate, -tau_i . omega, so the rotational energy only falls
 * (d/dt of omega.I.omega/2 is omega.tau). The wire format is little-endian; this example
 * assumes a little-endian machine (x86, ARM as usually run). */
#define _POSIX_C_SOURCE 200112L
#include <arpa/inet.h>
#include <math.h>
#include <netdb.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

enum { MAGIC = 0x4C495349, VERSION = 1, HELLO = 1, SENSORS = 2, COMMAND = 3, BYE = 4 };
enum { MAX_THRUSTERS = 64, MAX_PAYLOAD = 4096 };
/* Duty per rad/s of opposed rate, per unit of the valve's torque direction. */
static const double GAIN_S_PER_RAD = 50.0;

static int read_all(int fd, void *buf, size_t n) {
    uint8_t *p = buf;
    while (n > 0) {
        ssize_t k = read(fd, p, n);
        if (k <= 0) return -1;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

static int write_all(int fd, const void *buf, size_t n) {
    const uint8_t *p = buf;
    while (n > 0) {
        ssize_t k = write(fd, p, n);
        if (k <= 0) return -1;
        p += k;
        n -= (size_t)k;
    }
    return 0;
}

/* One message: its kind, the payload in buf (its length in *len); -1 on a broken stream. */
static int read_message(int fd, uint8_t *buf, uint32_t *len) {
    uint8_t h[12];
    uint32_t magic;
    uint16_t version, kind;
    if (read_all(fd, h, sizeof h) < 0) return -1;
    memcpy(&magic, h, 4);
    memcpy(&version, h + 4, 2);
    memcpy(&kind, h + 6, 2);
    memcpy(len, h + 8, 4);
    if (magic != MAGIC || version != VERSION || *len > MAX_PAYLOAD) return -1;
    if (read_all(fd, buf, *len) < 0) return -1;
    return kind;
}

static int connect_to(const char *host, const char *port) {
    struct addrinfo hints = {0}, *res;
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    if (getaddrinfo(host, port, &hints, &res) != 0) return -1;
    /* impulso may still be starting: retry for ten seconds. */
    for (int tries = 0; tries < 200; ++tries) {
        int fd = socket(res->ai_family, res->ai_socktype, res->ai_protocol);
        if (fd >= 0 && connect(fd, res->ai_addr, res->ai_addrlen) == 0) {
            freeaddrinfo(res);
            return fd;
        }
        if (fd >= 0) close(fd);
        struct timespec pause = {0, 50 * 1000 * 1000};
        nanosleep(&pause, NULL);
    }
    freeaddrinfo(res);
    return -1;
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s HOST PORT\n", argv[0]);
        return 2;
    }
    int fd = connect_to(argv[1], argv[2]);
    if (fd < 0) {
        fprintf(stderr, "cannot connect to %s:%s\n", argv[1], argv[2]);
        return 1;
    }
    static uint8_t buf[MAX_PAYLOAD];
    uint32_t len;
    if (read_message(fd, buf, &len) != HELLO || len < 24) {
        fprintf(stderr, "expected HELLO\n");
        return 1;
    }
    uint32_t n;
    double period, torque[MAX_THRUSTERS][3];
    memcpy(&n, buf, 4);
    memcpy(&period, buf + 8, 8);
    if (n > MAX_THRUSTERS || len != 24 + 64 * n) {
        fprintf(stderr, "a HELLO for %u thrusters does not fit\n", n);
        return 1;
    }
    for (uint32_t i = 0; i < n; ++i) {
        double t[8]; /* position_b[3], direction_b[3], thrust, isp */
        memcpy(t, buf + 24 + 64 * i, sizeof t);
        double f[3] = {t[3] * t[6], t[4] * t[6], t[5] * t[6]};
        torque[i][0] = t[1] * f[2] - t[2] * f[1];
        torque[i][1] = t[2] * f[0] - t[0] * f[2];
        torque[i][2] = t[0] * f[1] - t[1] * f[0];
    }
    long answered = 0;
    for (;;) {
        int kind = read_message(fd, buf, &len);
        if (kind == BYE) break;
        if (kind != SENSORS || len != 8 + 19 * 8) {
            fprintf(stderr, "expected SENSORS or BYE\n");
            return 1;
        }
        uint64_t seq;
        double s[19]; /* t, q[4], omega_b[3], r[3], v[3], b[3], mass, mode */
        memcpy(&seq, buf, 8);
        memcpy(s, buf + 8, sizeof s);
        const double *w = s + 5;
        uint8_t out[12 + 16 + 8 * MAX_THRUSTERS];
        uint32_t magic = MAGIC, body = 16 + 8 * n, zero = 0;
        uint16_t version = VERSION, command = COMMAND;
        memcpy(out, &magic, 4);
        memcpy(out + 4, &version, 2);
        memcpy(out + 6, &command, 2);
        memcpy(out + 8, &body, 4);
        memcpy(out + 12, &seq, 8);
        memcpy(out + 20, &n, 4);
        memcpy(out + 24, &zero, 4);
        for (uint32_t i = 0; i < n; ++i) {
            double tn = sqrt(torque[i][0] * torque[i][0] + torque[i][1] * torque[i][1] + torque[i][2] * torque[i][2]);
            double opposed = tn > 0 ? -(torque[i][0] * w[0] + torque[i][1] * w[1] + torque[i][2] * w[2]) / tn : 0.0;
            double duty = fmin(1.0, fmax(0.0, GAIN_S_PER_RAD * opposed));
            double on = duty * period;
            memcpy(out + 28 + 8 * i, &on, 8);
        }
        if (write_all(fd, out, 12 + body) < 0) {
            fprintf(stderr, "impulso went away\n");
            return 1;
        }
        ++answered;
    }
    close(fd);
    printf("periods answered: %ld\n", answered);
    return 0;
}

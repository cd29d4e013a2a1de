/* The arithmetic floor of one SeatedHuman communication step, in portable C (built by
 * scripts/bench.py with `cc -O3`, no machine-specific flags): an exact first-order-hold step
 * x+ = Phi x + G0 u + G1 du of n = 56 states, then y = C x + D u, with
 *   - Phi dense (n x n), or
 *   - Phi as 28 2x2 blocks (the modal form),
 * for 1 input and 1 output, and for 4 inputs and 14 outputs. Prints ns per step of each (best
 * of 5 runs of 2 000 000 steps). With arguments `dense|modal INPUTS OUTPUTS STEPS RUNS` it
 * times that one case alone and prints its ns per step (best of RUNS runs of STEPS steps),
 * for scripts/bench.py's runs interleaved with the FMU's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define N 56
#define M 4
#define P 14
#define STEPS 2000000
#define REPEATS 5

static double phi[N][N], g0[M][N], g1[M][N], c[P][N], d[P][M], blocks[N / 2][4];
static double x[N], x_next[N], y[P];

static double uniform(unsigned *seed) {
    *seed = *seed * 1103515245u + 12345u;
    return ((*seed >> 8) & 0xffff) / 32768.0 - 1.0;
}

static void fill(void) {
    unsigned seed = 7;
    for (int i = 0; i < N; i++) {
        for (int j = 0; j < N; j++) phi[i][j] = 0.5 * uniform(&seed) / N;
        for (int j = 0; j < M; j++) { g0[j][i] = 1e-3 * uniform(&seed); g1[j][i] = 1e-6 * uniform(&seed); }
    }
    for (int i = 0; i < P; i++) {
        for (int j = 0; j < N; j++) c[i][j] = uniform(&seed);
        for (int j = 0; j < M; j++) d[i][j] = uniform(&seed);
    }
    for (int b = 0; b < N / 2; b++) {
        double r = 0.999, w = 0.01 * (b + 1);
        blocks[b][0] = r * (1 - w * w / 2); blocks[b][1] = r * w; blocks[b][2] = -r * w; blocks[b][3] = r * (1 - w * w / 2);
    }
}

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

static void input_terms(int inputs, const double *u, const double *du) {
    for (int j = 0; j < inputs; j++)
        for (int i = 0; i < N; i++) x_next[i] += g0[j][i] * u[j] + g1[j][i] * du[j];
}

/* Four partial sums per output row: a row is a dot product, its additions otherwise one
 * chain of dependent adds. */
static void outputs(int inputs, int count, const double *u) {
    for (int o = 0; o < count; o++) {
        double s[4] = {0, 0, 0, 0};
        for (int j = 0; j < N; j += 4)
            for (int k = 0; k < 4; k++) s[k] += c[o][j + k] * x[j + k];
        double sum = (s[0] + s[1]) + (s[2] + s[3]);
        for (int j = 0; j < inputs; j++) sum += d[o][j] * u[j];
        y[o] = sum;
    }
}

/* phi is stored by columns (phi[j] is column j): the product is a sum of columns, which a
 * compiler vectorises without reassociating a dot product. */
static void step_dense(int inputs, int count, const double *u, const double *du) {
    for (int i = 0; i < N; i++) x_next[i] = 0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++) x_next[i] += phi[j][i] * x[j];
    input_terms(inputs, u, du);
    for (int i = 0; i < N; i++) x[i] = x_next[i];
    outputs(inputs, count, u);
}

static void step_modal(int inputs, int count, const double *u, const double *du) {
    for (int b = 0; b < N / 2; b++) {
        double z0 = x[2 * b], z1 = x[2 * b + 1];
        x_next[2 * b] = blocks[b][0] * z0 + blocks[b][1] * z1;
        x_next[2 * b + 1] = blocks[b][2] * z0 + blocks[b][3] * z1;
    }
    input_terms(inputs, u, du);
    for (int i = 0; i < N; i++) x[i] = x_next[i];
    outputs(inputs, count, u);
}

static double best_ns(void (*step)(int, int, const double *, const double *), int inputs, int count, long steps, int repeats) {
    double best = 1e300, checksum = 0;
    for (int r = 0; r < repeats; r++) {
        for (int i = 0; i < N; i++) x[i] = 0;
        double start = now_ns();
        for (long k = 0; k < steps; k++) {
            double u[M] = {0.05 * (double)(k % 23 - 11), 0.1, -0.1, 0.2}, du[M] = {0.3, 0, 0, 0};
            step(inputs, count, u, du);
            checksum += y[0];
        }
        double per_step = (now_ns() - start) / steps;
        if (per_step < best) best = per_step;
    }
    if (checksum == 12345.678) printf("unlikely\n");
    return best;
}

/* A whole number in [low, high] from `text`, or -1. */
static long whole(const char *text, long low, long high) {
    char *end;
    long value = strtol(text, &end, 10);
    return (*text != '\0' && *end == '\0' && value >= low && value <= high) ? value : -1;
}

int main(int argc, char **argv) {
    fill();
    if (argc == 6) {
        int dense = strcmp(argv[1], "dense") == 0, modal = strcmp(argv[1], "modal") == 0;
        long inputs = whole(argv[2], 1, M), outputs = whole(argv[3], 1, P), steps = whole(argv[4], 1, 1000000000L), runs = whole(argv[5], 1, 1000);
        if ((dense || modal) && inputs > 0 && outputs > 0 && steps > 0 && runs > 0) {
            printf("%.2f\n", best_ns(dense ? step_dense : step_modal, (int)inputs, (int)outputs, steps, (int)runs));
            return 0;
        }
    }
    if (argc != 1) {
        fprintf(stderr, "usage: step_floor [dense|modal INPUTS(1-%d) OUTPUTS(1-%d) STEPS RUNS]\n", M, P);
        return 2;
    }
    printf("dense_1_1 %.2f\n", best_ns(step_dense, 1, 1, STEPS, REPEATS));
    printf("dense_4_14 %.2f\n", best_ns(step_dense, M, P, STEPS, REPEATS));
    printf("modal_1_1 %.2f\n", best_ns(step_modal, 1, 1, STEPS, REPEATS));
    printf("modal_4_14 %.2f\n", best_ns(step_modal, M, P, STEPS, REPEATS));
    return 0;
}

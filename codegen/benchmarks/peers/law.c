/* The paper's tracking law u with its 6x12 Jacobian: Kirchhoff's generated C against CasADi's
 * (SX, with and without CSE; gen_casadi.py), on the same 1000 random states. Prints, per
 * implementation, the time per call (the minimum over ROUNDS rounds of the mean over the
 * inputs, the implementations interleaved within each round) and the largest difference of
 * any output from Kirchhoff's, relative to that output's largest entry.
 *
 *   law ROUNDS    (built by law.sh) */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "cas_control_law.h"
#include "cas_control_law_cse.h"
#include "kirchhoff_generated_f64.h"

#define N 1000
#define ENTRIES 98

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

static kirchhoff_f64_tracking_args args[N];
static double u[3][N][6], jac[3][N][72];

static void kirchhoff(int i) { kirchhoff_f64_control_law_jacobian(&args[i], u[0][i], jac[0][i]); }
static void casadi(int i) {
    const double *arg[1] = {(const double *)&args[i]};
    double *res[2] = {u[1][i], jac[1][i]};
    cas_control_law(arg, res, 0, 0, 0);
}
static void casadi_cse(int i) {
    const double *arg[1] = {(const double *)&args[i]};
    double *res[2] = {u[2][i], jac[2][i]};
    cas_control_law_cse(arg, res, 0, 0, 0);
}

/* uniform in [-1, 1) from a fixed linear congruential sequence */
static double draw(void) {
    static unsigned long long s = 20261224ULL;
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

static void unit(double *q) {
    double n = 0;
    for (int k = 0; k < 4; ++k) n += q[k] * q[k];
    n = sqrt(n);
    for (int k = 0; k < 4; ++k) q[k] /= n;
}

int main(int argc, char **argv) {
    int rounds = argc > 1 ? atoi(argv[1]) : 30;
    for (int i = 0; i < N; ++i) {
        double *x = (double *)&args[i];
        for (int k = 0; k < ENTRIES; ++k) x[k] = draw();
        unit(args[i].q);
        unit(args[i].q_d);
    }
    void (*impl[3])(int) = {kirchhoff, casadi, casadi_cse};
    const char *name[3] = {"kirchhoff C", "casadi", "casadi cse"};
    double best[3] = {1e300, 1e300, 1e300};
    for (int r = 0; r < rounds; ++r)
        for (int k = 0; k < 3; ++k) {
            double t0 = now();
            for (int i = 0; i < N; ++i) impl[k](i);
            double ns = (now() - t0) / N;
            if (ns < best[k]) best[k] = ns;
        }
    int bad = 0;
    for (int k = 0; k < 3; ++k) {
        double worst = 0;
        for (int i = 0; i < N; ++i) {
            double su = 0, sj = 0, du = 0, dj = 0;
            for (int m = 0; m < 6; ++m) {
                su = fmax(su, fabs(u[0][i][m]));
                du = fmax(du, fabs(u[k][i][m] - u[0][i][m]));
            }
            for (int m = 0; m < 72; ++m) {
                sj = fmax(sj, fabs(jac[0][i][m]));
                dj = fmax(dj, fabs(jac[k][i][m] - jac[0][i][m]));
            }
            worst = fmax(worst, fmax(du / su, dj / sj));
        }
        /* the three compute one function: they agree to rounding, or the declarations differ */
        if (!(worst <= 1e-13)) bad = 1;
        printf("%s\t%.1f\t%.1e\n", name[k], best[k], worst);
    }
    return bad;
}

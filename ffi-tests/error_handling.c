/* Each bad input through the C ABI returns its documented status, and the
 * handle stays usable: after every failed call below, the handle steps to
 * exactly where a handle that never saw a bad call steps (compared with
 * memcmp). Run by capi/tests/ffi.rs under valgrind. Exit status 0 on
 * success; each failure prints its line. (After FINUFFT's error_handling.c.) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "janus.h"

#define NB 3

static int failures = 0;

#define EXPECT(call, status)                                                              \
    do {                                                                                  \
        janus_status got_ = (call);                                                       \
        if (got_ != (status)) {                                                           \
            fprintf(stderr, "line %d: %s gave %d (%s), expected %s\n", __LINE__, #call,   \
                    (int)got_, janus_status_message(got_), #status);                      \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

static const double X[NB] = {0.0, 3.0, 1.4}, Y[NB] = {0.0, 0.2, 2.6};
static const double THETA[NB] = {0.3, 2.0, -1.2}, B[NB] = {0.0, 0.2, -0.1};
static const double R[NB] = {1.25, 1.25, 1.25};

static void identity(int64_t n, const double *x, double *y, void *user) {
    (void)user;
    for (int64_t k = 0; k < n; k++) y[k] = 2.0 * x[k];
}

/* y = diag(1, 2, .., n) x; returns -7 at call *user (a counter of calls
 * follows it), 0 before. */
static int32_t failing(int64_t n, const double *x, double *y, void *user) {
    int64_t *c = user;
    if (++c[1] == c[0]) return -7;
    for (int64_t k = 0; k < n; k++) y[k] = (double)(k + 1) * x[k];
    return 0;
}

static janus_simulation *make(const janus_params *p, const janus_options *o) {
    janus_simulation *sim = NULL;
    EXPECT(janus_simulation_create(p, o, NB, X, Y, THETA, B, R, &sim), JANUS_STATUS_OK);
    return sim;
}

static void state(janus_simulation *sim, double *s, double *time, int64_t *steps) {
    double prev[3 * NB], pdt;
    int64_t has;
    EXPECT(janus_simulation_get_state(sim, time, steps, s, s + NB, s + 2 * NB, &has, &pdt, prev,
                                      prev + NB, prev + 2 * NB),
           JANUS_STATUS_OK);
}

int main(void) {
    janus_params p;
    janus_options o;
    p.struct_size = sizeof p;
    EXPECT(janus_params_default(&p), JANUS_STATUS_OK);
    o.struct_size = sizeof o;
    EXPECT(janus_options_default(&o), JANUS_STATUS_OK);
    EXPECT(janus_params_default(NULL), JANUS_STATUS_NULL_POINTER);
    if (janus_abi_version() != JANUS_ABI_VERSION) {
        fprintf(stderr, "ABI version %u, header %d\n", janus_abi_version(), JANUS_ABI_VERSION);
        failures++;
    }
    janus_simulation *sim = make(&p, &o), *reference = make(&p, &o), *out = NULL;
    double x[NB], y[NB], s[3 * NB], zero[NB] = {0};

    /* NULL pointers. */
    EXPECT(janus_simulation_create(NULL, &o, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_create(&p, NULL, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_create(&p, &o, NB, NULL, Y, THETA, B, R, &out), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_create(&p, &o, NB, X, Y, THETA, B, NULL, &out), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_create(&p, &o, NB, X, Y, THETA, B, R, NULL), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_step(NULL, 0.01, NULL), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_dynamics(sim, NULL, s, s, s, s, s, s, s), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_set_state(sim, 0.0, 0, NULL, Y, THETA, 0, 0.0, NULL, NULL, NULL),
           JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_set_state(sim, 0.0, 0, X, Y, THETA, 1, 0.01, NULL, zero, zero),
           JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_diagnostics(sim, NULL), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_fluid_velocity(sim, 1, X, Y, NULL, x), JANUS_STATUS_NULL_POINTER);
    {
        janus_options cb = o;
        cb.flow = JANUS_FLOW_CALLBACK; /* without a callback */
        EXPECT(janus_simulation_create(&p, &cb, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_NULL_POINTER);
    }
    janus_simulation_free(NULL);

    /* Wrong or too small struct_size. */
    {
        janus_options bad = o;
        size_t sizes[] = {0, 4, sizeof(size_t), 20, sizeof(janus_options) + 8};
        for (size_t k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
            bad.struct_size = sizes[k];
            EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out),
                   JANUS_STATUS_BAD_STRUCT_SIZE);
        }
        janus_params badp = p;
        badp.struct_size = 1;
        EXPECT(janus_simulation_create(&badp, &o, NB, X, Y, THETA, B, R, &out),
               JANUS_STATUS_BAD_STRUCT_SIZE);
        janus_step_report report;
        report.struct_size = sizeof report;
        EXPECT(janus_step_report_default(&report), JANUS_STATUS_OK);
        report.struct_size = 3;
        EXPECT(janus_simulation_step(sim, 0.01, &report), JANUS_STATUS_BAD_STRUCT_SIZE);
        janus_diagnostics d;
        d.struct_size = sizeof d;
        EXPECT(janus_diagnostics_default(&d), JANUS_STATUS_OK);
        d.struct_size = sizeof d + 8;
        EXPECT(janus_simulation_diagnostics(sim, &d), JANUS_STATUS_BAD_STRUCT_SIZE);
    }

    /* Nb <= 0. */
    EXPECT(janus_simulation_create(&p, &o, 0, X, Y, THETA, B, R, &out), JANUS_STATUS_NO_PARTICLES);
    EXPECT(janus_simulation_create(&p, &o, -2, X, Y, THETA, B, R, &out), JANUS_STATUS_NO_PARTICLES);

    /* Odd or too small N. */
    {
        janus_options bad = o;
        bad.points = 15;
        EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_BAD_POINT_COUNT);
        bad.points = 6;
        EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_BAD_POINT_COUNT);
        bad.points = -16;
        EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_INVALID_PARAMETER);
    }

    /* Other bad options and parameters. */
    {
        janus_options bad = o;
        bad.flow = 99;
        EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_INVALID_PARAMETER);
        bad = o;
        bad.threads = -1;
        EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_INVALID_PARAMETER);
        bad = o;
        bad.gmres_tol = 0.0;
        EXPECT(janus_simulation_create(&p, &bad, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_INVALID_PARAMETER);
        janus_params badp = p;
        badp.rho = -1.0;
        EXPECT(janus_simulation_create(&badp, &o, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_NON_POSITIVE);
        badp = p;
        badp.mu = NAN;
        EXPECT(janus_simulation_create(&badp, &o, NB, X, Y, THETA, B, R, &out), JANUS_STATUS_NON_FINITE);
    }

    /* NaN or infinite coordinates, overlapping particles: at creation and in set_state. */
    memcpy(x, X, sizeof x);
    memcpy(y, Y, sizeof y);
    x[1] = NAN;
    EXPECT(janus_simulation_create(&p, &o, NB, x, Y, THETA, B, R, &out), JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_set_state(sim, 0.0, 0, x, Y, THETA, 0, 0.0, NULL, NULL, NULL), JANUS_STATUS_NON_FINITE);
    y[2] = INFINITY;
    EXPECT(janus_simulation_create(&p, &o, NB, X, y, THETA, B, R, &out), JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_set_state(sim, 0.0, 0, X, y, THETA, 0, 0.0, NULL, NULL, NULL), JANUS_STATUS_NON_FINITE);
    x[1] = 1.0; /* 1 nm from particle 0: the disks of radius 1.25 overlap */
    EXPECT(janus_simulation_create(&p, &o, NB, x, Y, THETA, B, R, &out), JANUS_STATUS_OVERLAP);
    EXPECT(janus_simulation_set_state(sim, 0.0, 0, x, Y, THETA, 0, 0.0, NULL, NULL, NULL), JANUS_STATUS_OVERLAP);
    {
        char detail[128];
        size_t n = janus_last_error_message(detail, sizeof detail);
        if (n == 0 || strstr(detail, "overlap") == NULL) {
            fprintf(stderr, "overlap detail: '%s'\n", detail);
            failures++;
        }
    }
    EXPECT(janus_simulation_set_state(sim, 0.0, -1, X, Y, THETA, 0, 0.0, NULL, NULL, NULL), JANUS_STATUS_INVALID_PARAMETER);
    EXPECT(janus_simulation_set_state(sim, 0.0, 0, X, Y, THETA, 1, -0.01, zero, zero, zero), JANUS_STATUS_NON_POSITIVE);

    /* dt <= 0, or not finite. */
    EXPECT(janus_simulation_step(sim, 0.0, NULL), JANUS_STATUS_NON_POSITIVE);
    EXPECT(janus_simulation_step(sim, -0.01, NULL), JANUS_STATUS_NON_POSITIVE);
    EXPECT(janus_simulation_step(sim, NAN, NULL), JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_step(sim, INFINITY, NULL), JANUS_STATUS_NON_FINITE);

    /* Field evaluation: a target inside a particle. */
    {
        double tx = 0.1, ty = 0.0, u;
        EXPECT(janus_simulation_order_parameter(sim, 1, &tx, &ty, &u), JANUS_STATUS_INVALID_PARAMETER);
        EXPECT(janus_simulation_order_parameter(sim, -1, &tx, &ty, &u), JANUS_STATUS_INVALID_PARAMETER);
    }

    /* Too small workspaces. */
    {
        size_t bytes;
        EXPECT(janus_simulation_workspace_size(&p, &o, NB, &bytes), JANUS_STATUS_OK);
        EXPECT(janus_simulation_workspace_size(&p, &o, 0, &bytes), JANUS_STATUS_NO_PARTICLES);
        void *memory = malloc(bytes);
        EXPECT(janus_simulation_create_in(&p, &o, NB, X, Y, THETA, B, R, memory, bytes / 2, &out),
               JANUS_STATUS_BUFFER_TOO_SMALL);
        EXPECT(janus_simulation_create_in(&p, &o, NB, X, Y, THETA, B, R, memory, 16, &out),
               JANUS_STATUS_BUFFER_TOO_SMALL);
        EXPECT(janus_simulation_create_in(&p, &o, NB, X, Y, THETA, B, R, NULL, bytes, &out),
               JANUS_STATUS_NULL_POINTER);
        free(memory);

        int64_t len;
        EXPECT(janus_gmres_workspace_size(4, 4, &len), JANUS_STATUS_OK);
        EXPECT(janus_gmres_workspace_size(0, 4, &len), JANUS_STATUS_NO_PARTICLES);
        EXPECT(janus_gmres_workspace_size(4, 0, &len), JANUS_STATUS_INVALID_PARAMETER);
        double bvec[4] = {1, 2, 3, 4}, xvec[4] = {0}, work[64];
        janus_gmres_params gp;
        janus_gmres_info info;
        gp.struct_size = sizeof gp;
        EXPECT(janus_gmres_params_default(&gp), JANUS_STATUS_OK);
        info.struct_size = sizeof info;
        EXPECT(janus_gmres_info_default(&info), JANUS_STATUS_OK);
        EXPECT(janus_gmres(4, identity, NULL, bvec, xvec, &gp, work, len - 1, &info),
               JANUS_STATUS_BUFFER_TOO_SMALL);
        EXPECT(janus_gmres(4, NULL, NULL, bvec, xvec, &gp, work, len, &info), JANUS_STATUS_NULL_POINTER);
        EXPECT(janus_gmres(4, identity, NULL, bvec, xvec, &gp, work, len, &info), JANUS_STATUS_OK);
        if (info.iterations != 1 || fabs(xvec[3] - 2.0) > 1e-14) {
            fprintf(stderr, "gmres: %lld iterations, x[3] = %g\n", (long long)info.iterations, xvec[3]);
            failures++;
        }
        /* janus_gmres_checked: a callback failing at call k stops GMRES there,
         * x and info untouched; without a failure it solves. */
        for (int64_t k = 1; k <= 4; k++) {
            int64_t counter[2] = {k, 0};
            double guess[4] = {0.5, -1, 2, 0.25};
            janus_gmres_info untouched = info;
            untouched.iterations = -5;
            EXPECT(janus_gmres_checked(4, failing, counter, bvec, guess, &gp, work, len + 4,
                                       &untouched),
                   JANUS_STATUS_CALLBACK_FAILED);
            char detail[256], want[256];
            janus_last_error_message(detail, sizeof detail);
            snprintf(want, sizeof want,
                     "the matvec callback returned -7 at call %lld: GMRES stopped there, x unchanged",
                     (long long)k);
            if (counter[1] != k || guess[0] != 0.5 || guess[1] != -1 || guess[2] != 2 ||
                guess[3] != 0.25 || untouched.iterations != -5 || strcmp(detail, want) != 0) {
                fprintf(stderr, "gmres_checked failing at call %lld: %lld calls, x[0] = %g, %s\n",
                        (long long)k, (long long)counter[1], guess[0], detail);
                failures++;
            }
        }
        {
            int64_t counter[2] = {0, 0};
            double guess[4] = {0, 0, 0, 0};
            EXPECT(janus_gmres_checked(4, failing, counter, bvec, guess, &gp, work, len + 3, &info),
                   JANUS_STATUS_BUFFER_TOO_SMALL);
            EXPECT(janus_gmres_checked(4, NULL, counter, bvec, guess, &gp, work, len + 4, &info),
                   JANUS_STATUS_NULL_POINTER);
            EXPECT(janus_gmres_checked(4, failing, counter, bvec, guess, &gp, work, len + 4, &info),
                   JANUS_STATUS_OK);
            for (int i = 0; i < 4; i++)
                if (fabs(guess[i] - bvec[i] / (i + 1)) > 1e-14) {
                    fprintf(stderr, "gmres_checked: x[%d] = %g\n", i, guess[i]);
                    failures++;
                }
        }
        double yv[2] = {1, 1}, f[2] = {1, 2};
        EXPECT(janus_adams_bashforth2(2, yv, f, NULL, 0.0, 0.0), JANUS_STATUS_NON_POSITIVE);
        EXPECT(janus_adams_bashforth2(2, yv, f, f, -1.0, 0.1), JANUS_STATUS_NON_POSITIVE);
        EXPECT(janus_adams_bashforth2(0, yv, f, NULL, 0.0, 0.1), JANUS_STATUS_NO_PARTICLES);
    }

    /* The thermal square root's bound: janus_options.sqrt_max_products out of
     * [1, 1000] refused at creation naming it; a real step whose square root needs more
     * products than allowed is NO_CONVERGENCE with its detail, the state
     * (positions, time, step count) unchanged, and that state continued at
     * the default bound lands where a fresh handle's first step does (the
     * random stream is (seed, steps): it did not advance). */
    {
        janus_params hot = p;
        hot.kbt = 4.11;
        janus_options bound = o;
        int64_t bad_bounds[] = {0, 1001, -1};
        for (size_t k = 0; k < 3; k++) {
            char detail[256];
            bound.sqrt_max_products = bad_bounds[k];
            EXPECT(janus_simulation_create(&hot, &bound, NB, X, Y, THETA, B, R, &out),
                   JANUS_STATUS_INVALID_PARAMETER);
            janus_last_error_message(detail, sizeof detail);
            if (strstr(detail, "sqrt_max_products") == NULL) {
                fprintf(stderr, "sqrt_max_products = %lld: '%s'\n", (long long)bad_bounds[k], detail);
                failures++;
            }
        }
        bound.sqrt_max_products = 2;
        janus_simulation *short_root = make(&hot, &bound), *fresh = make(&hot, &o);
        double before[3 * NB], after[3 * NB], t0, t1;
        int64_t k0, k1;
        state(short_root, before, &t0, &k0);
        EXPECT(janus_simulation_step(short_root, 0.01, NULL), JANUS_STATUS_NO_CONVERGENCE);
        char detail[512];
        janus_last_error_message(detail, sizeof detail);
        if (strstr(detail, "square root") == NULL ||
            strstr(detail, "after 2 mobility products") == NULL ||
            strstr(detail, "sqrt_max_products") == NULL) {
            fprintf(stderr, "square root detail: '%s'\n", detail);
            failures++;
        }
        state(short_root, after, &t1, &k1);
        if (k1 != k0 || k1 != 0 || t1 != t0 || memcmp(before, after, sizeof before) != 0) {
            fprintf(stderr, "the refused thermal step changed the state\n");
            failures++;
        }
        janus_simulation *resumed = make(&hot, &o);
        EXPECT(janus_simulation_set_state(resumed, t1, k1, after, after + NB, after + 2 * NB, 0,
                                          0.0, NULL, NULL, NULL),
               JANUS_STATUS_OK);
        EXPECT(janus_simulation_step(resumed, 0.01, NULL), JANUS_STATUS_OK);
        EXPECT(janus_simulation_step(fresh, 0.01, NULL), JANUS_STATUS_OK);
        state(resumed, after, &t1, &k1);
        state(fresh, before, &t0, &k0);
        if (k1 != 1 || k0 != 1 || t1 != t0 || memcmp(before, after, sizeof before) != 0) {
            fprintf(stderr, "the thermal run continued from the refused step differs\n");
            failures++;
        }
        janus_simulation_free(short_root);
        janus_simulation_free(fresh);
        janus_simulation_free(resumed);
    }

    /* The handle is usable and unchanged: one step lands where the reference's does. */
    {
        double s_ref[3 * NB], t, t_ref;
        int64_t k, k_ref;
        EXPECT(janus_simulation_step(sim, 0.01, NULL), JANUS_STATUS_OK);
        EXPECT(janus_simulation_step(reference, 0.01, NULL), JANUS_STATUS_OK);
        state(sim, s, &t, &k);
        state(reference, s_ref, &t_ref, &k_ref);
        if (k != 1 || k_ref != 1 || t != t_ref || memcmp(s, s_ref, sizeof s) != 0) {
            fprintf(stderr, "the handle changed under bad input\n");
            failures++;
        }
    }
    if (strcmp(janus_status_message(1000), "unknown status") != 0) failures++;
    janus_simulation_free(sim);
    janus_simulation_free(reference);
    if (failures == 0) printf("error_handling: all statuses as documented\n");
    return failures != 0;
}

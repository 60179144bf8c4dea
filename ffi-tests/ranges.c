/* Issue 11's out-of-range inputs through the C ABI, as its audit tried them
 * from C: each was accepted and then hung, or answered wrongly with OK;
 * each is now refused with a status and a detail naming the parameter (the
 * state unchanged), or answered correctly. Every case is refused or solved
 * before any long computation starts: bounded in time by construction.
 * Run under valgrind by capi/tests/ffi.rs.
 *
 * Exit status 0 on success; each failure prints its line. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "janus.h"

static int failures = 0;

/* `call` gives `status`, and (unless OK) a detail containing `what`. */
#define REFUSED(call, status, what)                                                       \
    do {                                                                                  \
        janus_status got_ = (call);                                                       \
        char detail_[256];                                                                \
        janus_last_error_message(detail_, sizeof detail_);                                \
        if (got_ != (status) || strstr(detail_, (what)) == NULL) {                        \
            fprintf(stderr, "line %d: %s gave %d (%s), expected %s naming '%s'\n",        \
                    __LINE__, #call, (int)got_, detail_, #status, (what));                \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

#define CHECK(condition)                                                                  \
    do {                                                                                  \
        if (!(condition)) {                                                               \
            fprintf(stderr, "line %d: %s\n", __LINE__, #condition);                       \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

static const double X[3] = {0.0, 2.9, 5.8}, Y[3] = {0.0, 0.1, -0.1};
static const double THETA[3] = {0.0, 1.0, 2.0}, R[3] = {1.25, 1.25, 1.25};
static const double B[3] = {0.5, 1.0, 2.0};

static janus_status create(const janus_params *p, const janus_options *o, const double *b,
                           janus_simulation **sim) {
    return janus_simulation_create(p, o, 3, X, Y, THETA, b, R, sim);
}

/* The state's time, step count and positions, as doubles. */
static void state(janus_simulation *sim, double out[12]) {
    int64_t steps = 0, has = 0;
    double pdt = 0, prev[9];
    CHECK(janus_simulation_get_state(sim, &out[0], &steps, &out[3], &out[6], &out[9], &has,
                                     &pdt, prev, prev + 3, prev + 6) == JANUS_STATUS_OK);
    out[1] = (double)steps;
    out[2] = pdt;
}

static void creation(const janus_params *defaults, const janus_options *o) {
    janus_simulation *sim = NULL;
    /* item 1: the first step hung (2 radius / rho iterations) */
    double rhos[] = {1e-9, 1e-12, 1e300};
    for (int k = 0; k < 3; k++) {
        janus_params p = *defaults;
        p.rho = rhos[k];
        REFUSED(create(&p, o, B, &sim), JANUS_STATUS_INVALID_PARAMETER, "rho / radius");
    }
    /* item 5: b*b overflowed, the particle silently neutral */
    double big_b[3] = {0.5, 1e154, 2.0};
    REFUSED(create(defaults, o, big_b, &sim), JANUS_STATUS_INVALID_PARAMETER, "b[1]");
    /* item 5: infinite velocities with hydrodynamics off */
    janus_options dry = *o;
    dry.hydrodynamics = 0;
    janus_params p = *defaults;
    p.mu = 1e-310;
    REFUSED(create(&p, &dry, B, &sim), JANUS_STATUS_INVALID_PARAMETER, "mu");
    /* item 5: zero iterations and a wrong energy */
    double tols[] = {1.0, 2.0};
    for (int k = 0; k < 2; k++) {
        janus_options bad = *o;
        bad.gmres_tol = tols[k];
        REFUSED(create(defaults, &bad, B, &sim), JANUS_STATUS_INVALID_PARAMETER, "GMRES tol");
    }
    CHECK(sim == NULL);
}

static void steps_and_fields(const janus_params *p, const janus_options *o) {
    janus_simulation *sim = NULL;
    CHECK(create(p, o, B, &sim) == JANUS_STATUS_OK);
    CHECK(janus_simulation_step(sim, 0.01, NULL) == JANUS_STATUS_OK);
    double before[12], after[12];
    state(sim, before);
    /* item 5: the state became unusable, or particles jumped 2e5 nm */
    REFUSED(janus_simulation_step(sim, 1e300, NULL), JANUS_STATUS_INVALID_PARAMETER, "dt");
    REFUSED(janus_simulation_step(sim, 5e-324, NULL), JANUS_STATUS_INVALID_PARAMETER, "dt");
    REFUSED(janus_simulation_step(sim, 1e6, NULL), JANUS_STATUS_INVALID_PARAMETER, "dt / dt_prev");
    /* found by the fuzz: the step counter wrapped negative */
    REFUSED(janus_simulation_set_state(sim, before[0], INT64_MAX, &before[3], &before[6],
                                       &before[9], 0, 0.0, NULL, NULL, NULL),
            JANUS_STATUS_INVALID_PARAMETER, "steps");
    state(sim, after);
    CHECK(memcmp(before, after, sizeof before) == 0);
    /* item 5: NaN with OK at a target of 1.7e308 */
    double tx[2] = {1.0, 1.7e308}, ty[2] = {3.0, 0.0}, u[2] = {7, 7}, v[2] = {7, 7};
    REFUSED(janus_simulation_fluid_velocity(sim, 2, tx, ty, u, v),
            JANUS_STATUS_INVALID_PARAMETER, "target x[1]");
    CHECK(u[0] == 7 && u[1] == 7 && v[0] == 7 && v[1] == 7);
    CHECK(janus_simulation_step(sim, 0.01, NULL) == JANUS_STATUS_OK);
    janus_simulation_free(sim);
}

static void adams_bashforth(void) {
    /* item 5: NaN with OK */
    double y[2] = {1.0, 2.0}, f[2] = {0.5, 0.25}, f_prev[2] = {0.5, 0.25};
    REFUSED(janus_adams_bashforth2(2, y, f, f_prev, 1e-300, 1e300), JANUS_STATUS_INVALID_PARAMETER,
            "dt / dt_prev");
    double nan_f[2] = {NAN, 0.0};
    REFUSED(janus_adams_bashforth2(2, y, nan_f, NULL, 0.0, 0.01), JANUS_STATUS_NON_FINITE, "f[0]");
    CHECK(y[0] == 1.0 && y[1] == 2.0);
}

/* A diag(1, 2, 3, 4) operator. */
static void diagonal(int64_t n, const double *x, double *y, void *user) {
    (void)user;
    for (int64_t i = 0; i < n; i++) y[i] = (double)(i + 1) * x[i];
}

static void gmres(void) {
    /* item 5: x = 0 and residual 0 for |b| <~ 1e-162 (true residual 1), and
     * NON_FINITE "norm of b" for |b| >~ 1e154 although every value is finite */
    double scales[] = {1e-320, 1e-170, 1e200, 1e307};
    janus_gmres_params p;
    p.struct_size = sizeof p;
    CHECK(janus_gmres_params_default(&p) == JANUS_STATUS_OK);
    int64_t len = 0;
    CHECK(janus_gmres_workspace_size(4, p.restart, &len) == JANUS_STATUS_OK);
    double work[512];
    CHECK(len <= 512);
    for (int k = 0; k < 4; k++) {
        double s = scales[k];
        double b[4] = {1.0 * s, -2.0 * s, 0.5 * s, 3.0 * s}, x[4] = {0, 0, 0, 0};
        janus_gmres_info info;
        info.struct_size = sizeof info;
        CHECK(janus_gmres_info_default(&info) == JANUS_STATUS_OK);
        CHECK(janus_gmres(4, diagonal, NULL, b, x, &p, work, len, &info) == JANUS_STATUS_OK);
        /* x_i = b_i / (i + 1): exact after four steps up to rounding */
        for (int i = 0; i < 4; i++) {
            double want = b[i] / (double)(i + 1);
            CHECK(fabs(x[i] - want) <= 1e-12 * fabs(want) || (s < 1e-300 && fabs(x[i] - want) <= 1e-323));
        }
        CHECK(info.residual <= p.tol && info.iterations >= 1);
    }
}

int main(void) {
    janus_params p;
    janus_options o;
    p.struct_size = sizeof p;
    o.struct_size = sizeof o;
    CHECK(janus_params_default(&p) == JANUS_STATUS_OK);
    CHECK(janus_options_default(&o) == JANUS_STATUS_OK);
    o.points = 8;
    creation(&p, &o);
    steps_and_fields(&p, &o);
    adams_bashforth();
    gmres();
    if (failures == 0) printf("ranges: all statuses as documented\n");
    return failures != 0;
}

/* An older caller: a program compiled against the first ABI's struct field
 * lists, linked with this library. It does not include janus.h: it declares
 * the structs as the first header did (janus_options without series_tol,
 * tolerance and design_gap; janus_diagnostics without closest_gap and
 * predicted_error; the other four structs have not changed) and the
 * functions it calls with them.
 *
 * Each struct lies at the end of a page followed by a PROT_NONE page, so a
 * read or write one byte past its end is a SIGSEGV; the rest of its page is
 * filled with a pattern that must survive, so a write before it shows too.
 * The program sets struct_size = sizeof before every janus_*_default, creates
 * the reference scene (three particles in a shear flow, as scene.c), steps it
 * STEPS times with a step report, reads the diagnostics, solves a small GMRES
 * problem, and checks that a struct_size of 0, cutting a field, or garbage is
 * refused with BAD_STRUCT_SIZE and writes nothing. It prints the last step's
 * report (9 values), the diagnostics (8 values) and the positions (9 values),
 * one a line with 17 significant digits; capi/tests/ffi.rs compares them with
 * the Rust API run with every default, so the missing fields must have taken
 * their defaults. Exit status 0 and "old caller: ok" on success. */
#define _DEFAULT_SOURCE
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#define NB 3
#define STEPS 4
#define SHEAR 0.05
#define DT 0.01
#define PATTERN 0xA5
#define BAD_STRUCT_SIZE 2
#define NULL_POINTER 1

/* The first ABI's structs (JANUS_ABI_VERSION 1). */
struct janus_params {
    size_t struct_size;
    double rho, gamma, repulsion_modulus, repulsion_distance, mu;
};
struct janus_options {
    size_t struct_size;
    int64_t points;
    double gmres_tol;
    int64_t gmres_restart, gmres_max_iters, hydrophobic, repulsion, hydrodynamics, flow;
    double shear_rate, taylor_green_amplitude, taylor_green_length;
    void (*flow_callback)(double, double, double *, double *, void *);
    void *flow_user;
    int64_t threads;
};
struct janus_gmres_params {
    size_t struct_size;
    double tol;
    int64_t restart, max_iters;
};
struct janus_gmres_info {
    size_t struct_size;
    int64_t iterations;
    double residual;
};
struct janus_step_report {
    size_t struct_size;
    int64_t hydrophobic_iterations;
    double hydrophobic_residual;
    int64_t mobility_iterations;
    double mobility_residual;
    int64_t repulsion, flow, screened_laplace_evaluations, stokes_evaluations, flow_samples;
    double seconds_hydrophobic, seconds_repulsion, seconds_flow, seconds_mobility,
        seconds_advance;
};
struct janus_diagnostics {
    size_t struct_size;
    double energy_hydrophobic, energy_repulsion, s2, local_s2, strain, area_fraction, center_x,
        center_y;
};
struct janus_simulation;

int32_t janus_params_default(struct janus_params *);
int32_t janus_options_default(struct janus_options *);
int32_t janus_gmres_params_default(struct janus_gmres_params *);
int32_t janus_gmres_info_default(struct janus_gmres_info *);
int32_t janus_step_report_default(struct janus_step_report *);
int32_t janus_diagnostics_default(struct janus_diagnostics *);
int32_t janus_simulation_create(const struct janus_params *, const struct janus_options *,
                                int64_t, const double *, const double *, const double *,
                                const double *, const double *, struct janus_simulation **);
int32_t janus_simulation_step(struct janus_simulation *, double, struct janus_step_report *);
int32_t janus_simulation_diagnostics(struct janus_simulation *, struct janus_diagnostics *);
int32_t janus_simulation_get_state(struct janus_simulation *, double *, int64_t *, double *,
                                   double *, double *, int64_t *, double *, double *, double *,
                                   double *);
void janus_simulation_free(struct janus_simulation *);
int32_t janus_gmres_workspace_size(int64_t, int64_t, int64_t *);
int32_t janus_gmres(int64_t, void (*)(int64_t, const double *, double *, void *), void *,
                    const double *, double *, const struct janus_gmres_params *, double *,
                    int64_t, struct janus_gmres_info *);
const char *janus_status_message(int32_t);
size_t janus_last_error_message(char *, size_t);

static int failures = 0;

static void expect(int32_t got, int32_t want, const char *what, int line) {
    if (got != want) {
        char detail[256];
        janus_last_error_message(detail, sizeof detail);
        fprintf(stderr, "line %d: %s gave %d (%s: %s), expected %d\n", line, what, (int)got,
                janus_status_message(got), detail, (int)want);
        failures++;
    }
}
#define EXPECT(call, status) expect((call), (status), #call, __LINE__)

/* `size` bytes ending at the end of a page that a PROT_NONE page follows;
 * the page's bytes before them hold PATTERN. Never unmapped (the process
 * ends). */
static void *guarded(size_t size) {
    size_t page = (size_t)sysconf(_SC_PAGESIZE);
    unsigned char *base =
        mmap(NULL, 2 * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED || mprotect(base + page, page, PROT_NONE) != 0) {
        perror("mmap");
        exit(1);
    }
    memset(base, PATTERN, page);
    return base + page - size;
}

/* Whether the bytes of the page before `p` still hold PATTERN. */
static int untouched_before(const void *p) {
    size_t page = (size_t)sysconf(_SC_PAGESIZE);
    const unsigned char *q = p, *start = (const unsigned char *)((uintptr_t)q & ~(page - 1));
    for (; start < q; start++)
        if (*start != PATTERN) return 0;
    return 1;
}

/* Bad sizes refused, nothing written; then the old size accepted. `fill` is
 * a janus_*_default taking the struct at `p` of `size` bytes. */
static void defaults(int32_t (*fill)(void *), void *p, size_t size, const char *what) {
    const size_t bad[] = {0, 3, 20, (size_t)-1, (size_t)0xA5A5A5A5A5A5A5A5u};
    unsigned char before[512];
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        memset(p, PATTERN, size);
        memcpy(p, &bad[k], sizeof(size_t));
        memcpy(before, p, size);
        if (fill(p) != BAD_STRUCT_SIZE || memcmp(before, p, size) != 0) {
            fprintf(stderr, "%s_default: struct_size %zu accepted or written\n", what, bad[k]);
            failures++;
        }
    }
    if (fill(NULL) != NULL_POINTER) {
        fprintf(stderr, "%s_default: NULL accepted\n", what);
        failures++;
    }
    memcpy(p, &size, sizeof(size_t));
    int32_t s = fill(p);
    size_t after;
    memcpy(&after, p, sizeof after);
    if (s != 0 || after != size) {
        fprintf(stderr, "%s_default: status %d, struct_size %zu of %zu\n", what, (int)s, after, size);
        failures++;
    }
}

/* The janus_*_default functions behind one signature, for defaults(). */
static int32_t params_default(void *p) { return janus_params_default(p); }
static int32_t options_default(void *p) { return janus_options_default(p); }
static int32_t gmres_params_default(void *p) { return janus_gmres_params_default(p); }
static int32_t gmres_info_default(void *p) { return janus_gmres_info_default(p); }
static int32_t step_report_default(void *p) { return janus_step_report_default(p); }
static int32_t diagnostics_default(void *p) { return janus_diagnostics_default(p); }

static void twice(int64_t n, const double *x, double *y, void *user) {
    (void)user;
    for (int64_t k = 0; k < n; k++) y[k] = 2.0 * x[k];
}

int main(void) {
    const double x[NB] = {0.0, 3.0, 1.4}, y[NB] = {0.0, 0.2, 2.6};
    const double theta[NB] = {0.3, 2.0, -1.2}, b[NB] = {0.0, 0.2, -0.1};
    const double radius[NB] = {1.25, 1.25, 1.25};
    struct janus_params *params = guarded(sizeof *params);
    struct janus_options *options = guarded(sizeof *options);
    struct janus_gmres_params *gp = guarded(sizeof *gp);
    struct janus_gmres_info *info = guarded(sizeof *info);
    struct janus_step_report *report = guarded(sizeof *report);
    struct janus_diagnostics *d = guarded(sizeof *d);
    defaults(params_default, params, sizeof *params, "params");
    defaults(options_default, options, sizeof *options, "options");
    defaults(gmres_params_default, gp, sizeof *gp, "gmres_params");
    defaults(gmres_info_default, info, sizeof *info, "gmres_info");
    defaults(step_report_default, report, sizeof *report, "step_report");
    defaults(diagnostics_default, d, sizeof *d, "diagnostics");
    if (params->rho != 5.0 || options->points != 16 || options->threads != 1 ||
        options->taylor_green_length != 2.0 || gp->tol != 1e-13 || gp->restart != 40 ||
        report->hydrophobic_iterations != -1) {
        fprintf(stderr, "the defaults differ from the first ABI's\n");
        failures++;
    }

    options->flow = 1; /* JANUS_FLOW_SHEAR */
    options->shear_rate = SHEAR;
    struct janus_simulation *sim = NULL;
    EXPECT(janus_simulation_create(params, options, NB, x, y, theta, b, radius, &sim), 0);
    if (sim == NULL) return 1;

    /* A bad report or diagnostics size is refused before anything is done or written. */
    unsigned char saved[sizeof *d > sizeof *report ? sizeof *d : sizeof *report];
    report->struct_size = 20;
    memcpy(saved, report, sizeof *report);
    EXPECT(janus_simulation_step(sim, DT, report), BAD_STRUCT_SIZE);
    if (memcmp(saved, report, sizeof *report) != 0) failures++;
    d->struct_size = 0;
    memcpy(saved, d, sizeof *d);
    EXPECT(janus_simulation_diagnostics(sim, d), BAD_STRUCT_SIZE);
    if (memcmp(saved, d, sizeof *d) != 0) failures++;

    report->struct_size = sizeof *report;
    d->struct_size = sizeof *d;
    for (int k = 0; k < STEPS; k++) EXPECT(janus_simulation_step(sim, DT, report), 0);
    EXPECT(janus_simulation_diagnostics(sim, d), 0);
    double s[3 * NB], prev[3 * NB], time, pdt;
    int64_t steps, has;
    EXPECT(janus_simulation_get_state(sim, &time, &steps, s, s + NB, s + 2 * NB, &has, &pdt, prev,
                                      prev + NB, prev + 2 * NB),
           0);
    janus_simulation_free(sim);
    if (steps != STEPS) failures++;

    /* GMRES with the old parameter and info structs: A = 2 I. */
    double rhs[4] = {1, 2, 3, 4}, sol[4] = {0}, work[64];
    int64_t len = 0;
    EXPECT(janus_gmres_workspace_size(4, gp->restart, &len), 0);
    if (len > 64) return 1;
    EXPECT(janus_gmres(4, twice, NULL, rhs, sol, gp, work, len, info), 0);
    if (info->struct_size != sizeof *info || info->iterations != 1 || fabs(sol[3] - 2.0) > 1e-14) {
        fprintf(stderr, "gmres: %lld iterations, x[3] = %g\n", (long long)info->iterations, sol[3]);
        failures++;
    }

    const void *structs[] = {params, options, gp, info, report, d};
    for (size_t k = 0; k < sizeof structs / sizeof structs[0]; k++)
        if (!untouched_before(structs[k])) {
            fprintf(stderr, "a byte before struct %zu was written\n", k);
            failures++;
        }

    const double r[9] = {(double)report->hydrophobic_iterations, report->hydrophobic_residual,
                         (double)report->mobility_iterations, report->mobility_residual,
                         (double)report->repulsion, (double)report->flow,
                         (double)report->screened_laplace_evaluations,
                         (double)report->stokes_evaluations, (double)report->flow_samples};
    const double g[8] = {d->energy_hydrophobic, d->energy_repulsion, d->s2, d->local_s2,
                         d->strain, d->area_fraction, d->center_x, d->center_y};
    for (int k = 0; k < 9; k++) printf("%.17g\n", r[k]);
    for (int k = 0; k < 8; k++) printf("%.17g\n", g[k]);
    for (int k = 0; k < 3 * NB; k++) printf("%.17g\n", s[k]);
    if (failures == 0) printf("old caller: ok\n");
    return failures != 0;
}

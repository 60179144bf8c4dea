/* Sizes, memory, threads and re-entrancy through the C ABI (issue 11):
 * every case returns its documented status at once, and nothing aborts.
 *
 *   limits                 size queries, the accuracy knob in caller memory,
 *                          thread counts, a re-entrant flow callback (run
 *                          under valgrind by capi/tests/ffi.rs);
 *   limits memory-limit    the same process under a 1 GiB address-space
 *                          limit (setrlimit): creations whose buffers cannot
 *                          be had are JANUS_STATUS_OUT_OF_MEMORY, a small
 *                          one still works.
 *
 * Exit status 0 on success; each failure prints its line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>

#include "janus.h"

static int failures = 0;

#define EXPECT(call, status)                                                              \
    do {                                                                                  \
        janus_status got_ = (call);                                                       \
        if (got_ != (status)) {                                                           \
            char detail_[256];                                                            \
            janus_last_error_message(detail_, sizeof detail_);                            \
            fprintf(stderr, "line %d: %s gave %d (%s: %s), expected %s\n", __LINE__,      \
                    #call, (int)got_, janus_status_message(got_), detail_, #status);      \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

/* The last error's detail contains `what`. */
static void detail_names(const char *what, int line) {
    char detail[256];
    janus_last_error_message(detail, sizeof detail);
    if (strstr(detail, what) == NULL) {
        fprintf(stderr, "line %d: detail '%s' does not name '%s'\n", line, detail, what);
        failures++;
    }
}

/* `nb` particles of radius 1.25 in a row, gaps 0.4 nm (arrays malloc'd). */
typedef struct {
    double *x, *y, *theta, *b, *r;
} row;

static row make_row(int64_t nb) {
    row w;
    double **arrays[5] = {&w.x, &w.y, &w.theta, &w.b, &w.r};
    for (int k = 0; k < 5; k++) *arrays[k] = calloc((size_t)nb, sizeof(double));
    for (int64_t i = 0; i < nb; i++) {
        w.x[i] = 2.9 * (double)i;
        w.theta[i] = 0.3 * (double)i;
        w.b[i] = 0.5;
        w.r[i] = 1.25;
    }
    return w;
}

static void free_row(row w) {
    free(w.x);
    free(w.y);
    free(w.theta);
    free(w.b);
    free(w.r);
}

/* What the re-entrant callback saw. */
typedef struct {
    janus_simulation *sim;
    janus_status len, step;
} reentry;

static void reentering(double x, double y, double *u, double *v, void *user) {
    reentry *r = user;
    int64_t nb;
    r->len = janus_simulation_len(r->sim, &nb);
    r->step = janus_simulation_step(r->sim, 0.01, NULL);
    janus_simulation_free(r->sim); /* refused: the handle is inside a step */
    *u = 0.01 * y;
    *v = 0.0 * x;
}

static void sizes_threads_reentry(const janus_params *p, const janus_options *o) {
    size_t bytes = 0;
    janus_simulation *sim = NULL;
    row w = make_row(3);

    /* Counts whose size overflows size_t: a status, nothing allocated. */
    EXPECT(janus_simulation_workspace_size(p, o, (int64_t)1 << 40, &bytes), JANUS_STATUS_OUT_OF_MEMORY);
    detail_names("nb = 1099511627776", __LINE__);
    EXPECT(janus_simulation_workspace_size(p, o, (int64_t)1 << 61, &bytes), JANUS_STATUS_OUT_OF_MEMORY);
    EXPECT(janus_simulation_workspace_size(p, o, INT64_MAX, &bytes), JANUS_STATUS_OUT_OF_MEMORY);
    /* A count that fits size_t is answered in constant time, however large:
     * on the direct path 8 (N^2 + 9) nb^2 bytes (N = 8) and some 30 kB per
     * particle; through the tree (JANUS_INTERACTIONS_AUTO, the default, at
     * this size) no quadratic term, under 100 kB per particle. */
    {
        janus_options direct = *o;
        direct.interactions = JANUS_INTERACTIONS_DIRECT;
        EXPECT(janus_simulation_workspace_size(p, &direct, 1000000, &bytes), JANUS_STATUS_OK);
        if (bytes < 8.0 * 73.0 * 1e12 || bytes > 8.0 * 73.0 * 1e12 + 1e11) {
            fprintf(stderr, "1e6 particles: %zu bytes\n", bytes);
            failures++;
        }
        EXPECT(janus_simulation_workspace_size(p, o, 1000000, &bytes), JANUS_STATUS_OK);
        if (bytes > 1e11) {
            fprintf(stderr, "1e6 particles through the tree: %zu bytes\n", bytes);
            failures++;
        }
    }

    /* The accuracy knob: sized from the particles; the positions-free query refuses it. */
    {
        janus_options knob = *o;
        knob.tolerance = 1e-6;
        EXPECT(janus_simulation_workspace_size(p, &knob, 3, &bytes), JANUS_STATUS_INVALID_PARAMETER);
        detail_names("options.tolerance", __LINE__);
        EXPECT(janus_simulation_workspace_size_for(p, &knob, 3, w.x, w.y, w.theta, w.b, w.r, &bytes),
               JANUS_STATUS_OK);
        char *memory = malloc(bytes + 1);
        EXPECT(janus_simulation_create_in(p, &knob, 3, w.x, w.y, w.theta, w.b, w.r, memory + 1, bytes - 1,
                                          &sim),
               JANUS_STATUS_BUFFER_TOO_SMALL);
        EXPECT(janus_simulation_create_in(p, &knob, 3, w.x, w.y, w.theta, w.b, w.r, memory + 1, bytes, &sim),
               JANUS_STATUS_OK);
        EXPECT(janus_simulation_step(sim, 0.01, NULL), JANUS_STATUS_OK);
        janus_simulation_free(sim);
        free(memory);
        size_t plain = 0;
        EXPECT(janus_simulation_workspace_size(p, o, 3, &plain), JANUS_STATUS_OK);
        EXPECT(janus_simulation_workspace_size_for(p, o, 3, w.x, w.y, w.theta, w.b, w.r, &bytes),
               JANUS_STATUS_OK);
        if (plain != bytes) {
            fprintf(stderr, "without the knob: %zu and %zu bytes\n", plain, bytes);
            failures++;
        }
    }

    /* Thread counts beyond JANUS_MAX_THREADS or negative: refused at once. */
    {
        janus_options t = *o;
        int64_t bad[] = {100000, JANUS_MAX_THREADS + 1, -1};
        for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
            t.threads = bad[k];
            EXPECT(janus_simulation_create(p, &t, 3, w.x, w.y, w.theta, w.b, w.r, &sim),
                   JANUS_STATUS_INVALID_PARAMETER);
            detail_names("options.threads", __LINE__);
            EXPECT(janus_simulation_workspace_size(p, &t, 3, &bytes), JANUS_STATUS_INVALID_PARAMETER);
        }
    }

    /* A flow callback calling back into its own handle: REENTRANT, and the
     * handle goes on. */
    {
        janus_options cb = *o;
        reentry r = {NULL, JANUS_STATUS_OK, JANUS_STATUS_OK};
        cb.flow = JANUS_FLOW_CALLBACK;
        cb.flow_callback = reentering;
        cb.flow_user = &r;
        EXPECT(janus_simulation_create(p, &cb, 3, w.x, w.y, w.theta, w.b, w.r, &r.sim), JANUS_STATUS_OK);
        EXPECT(janus_simulation_step(r.sim, 0.01, NULL), JANUS_STATUS_OK);
        EXPECT(r.len, JANUS_STATUS_REENTRANT);
        EXPECT(r.step, JANUS_STATUS_REENTRANT);
        int64_t nb = 0;
        EXPECT(janus_simulation_len(r.sim, &nb), JANUS_STATUS_OK);
        EXPECT(janus_simulation_step(r.sim, 0.01, NULL), JANUS_STATUS_OK);
        if (nb != 3) failures++;
        janus_simulation_free(r.sim);
    }
    free_row(w);
}

/* Under a 1 GiB address-space limit. */
static void memory_limit(const janus_params *p, const janus_options *o) {
    struct rlimit limit = {1L << 30, 1L << 30};
    if (setrlimit(RLIMIT_AS, &limit) != 0) {
        perror("setrlimit");
        failures++;
        return;
    }
    janus_simulation *sim = NULL;
    size_t bytes = 0;
    /* 20000 particles: the size query answers (about 820 GB), creation
     * cannot reserve the interaction matrix and says so. */
    row w = make_row(20000);
    EXPECT(janus_simulation_workspace_size(p, o, 20000, &bytes), JANUS_STATUS_OK);
    EXPECT(janus_simulation_create(p, o, 20000, w.x, w.y, w.theta, w.b, w.r, &sim), JANUS_STATUS_OUT_OF_MEMORY);
    detail_names("nb = 20000", __LINE__);
    if (sim != NULL) failures++;
    free_row(w);
    /* Without hydrophobic attraction: 200000 particles need about 2 GB of
     * mobility workspace. */
    {
        janus_options mob = *o;
        mob.hydrophobic = 0;
        row big = make_row(200000);
        EXPECT(janus_simulation_create(p, &mob, 200000, big.x, big.y, big.theta, big.b, big.r, &sim),
               JANUS_STATUS_OUT_OF_MEMORY);
        free_row(big);
    }
    /* The size queries that aborted (2^31 under a 4 GB limit, 2^40) do not
     * allocate: overflow is a status. */
    EXPECT(janus_simulation_workspace_size(p, o, (int64_t)1 << 31, &bytes), JANUS_STATUS_OUT_OF_MEMORY);
    EXPECT(janus_simulation_workspace_size(p, o, (int64_t)1 << 40, &bytes), JANUS_STATUS_OUT_OF_MEMORY);
    /* A small simulation still works under the limit. */
    row small = make_row(3);
    EXPECT(janus_simulation_create(p, o, 3, small.x, small.y, small.theta, small.b, small.r, &sim), JANUS_STATUS_OK);
    EXPECT(janus_simulation_step(sim, 0.01, NULL), JANUS_STATUS_OK);
    janus_simulation_free(sim);
    free_row(small);
}

int main(int argc, char **argv) {
    janus_params p;
    janus_options o;
    p.struct_size = sizeof p;
    o.struct_size = sizeof o;
    EXPECT(janus_params_default(&p), JANUS_STATUS_OK);
    EXPECT(janus_options_default(&o), JANUS_STATUS_OK);
    o.points = 8;
    if (argc > 1 && strcmp(argv[1], "memory-limit") == 0) {
        memory_limit(&p, &o);
    } else {
        sizes_threads_reentry(&p, &o);
    }
    if (failures == 0) printf("limits: all statuses as documented\n");
    return failures != 0;
}

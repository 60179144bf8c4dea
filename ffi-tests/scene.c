/* The reference scene through the C header: three particles in a shear
 * flow, every effect on, N = 16. Prints, before the first step and after
 * each of STEPS steps, the forces fx fy, torques, velocities vx vy omega,
 * the two energies and the positions x y theta, one value a line with 17
 * significant digits (exact for doubles). capi/tests/ffi.rs compares them
 * with the same scene run through the Rust API.
 *
 * usage: scene THREADS heap|callback|caller-memory [KBT SEED]
 *   heap           janus_simulation_create, JANUS_FLOW_SHEAR
 *   callback       the same shear as a C callback (JANUS_FLOW_CALLBACK)
 *   caller-memory  janus_simulation_create_in in a malloc'ed buffer
 *   KBT SEED       thermal noise: janus_params.kbt, janus_options.thermal_seed
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "janus.h"

#define NB 3
#define STEPS 4
#define SHEAR 0.05
#define DT 0.01

static void check(janus_status s, const char *what) {
    if (s != JANUS_STATUS_OK) {
        char detail[256];
        janus_last_error_message(detail, sizeof detail);
        fprintf(stderr, "%s: %s (%s)\n", what, janus_status_message(s), detail);
        exit(1);
    }
}

/* u_inf = (rate y, 0), rate behind the user pointer. */
static void shear(double x, double y, double *u, double *v, void *user) {
    (void)x;
    *u = *(const double *)user * y;
    *v = 0.0;
}

static void print(janus_simulation *sim) {
    double d[6 * NB], e[2], s[3 * NB], prev[3 * NB], time, pdt;
    int64_t steps, has;
    check(janus_simulation_dynamics(sim, d, d + NB, d + 2 * NB, d + 3 * NB, d + 4 * NB,
                                    d + 5 * NB, &e[0], &e[1]), "dynamics");
    check(janus_simulation_get_state(sim, &time, &steps, s, s + NB, s + 2 * NB, &has, &pdt,
                                     prev, prev + NB, prev + 2 * NB), "get_state");
    for (int k = 0; k < 6 * NB; k++) printf("%.17g\n", d[k]);
    printf("%.17g\n%.17g\n", e[0], e[1]);
    for (int k = 0; k < 3 * NB; k++) printf("%.17g\n", s[k]);
}

int main(int argc, char **argv) {
    if (argc != 3 && argc != 5) {
        fprintf(stderr, "usage: %s THREADS heap|callback|caller-memory [KBT SEED]\n", argv[0]);
        return 2;
    }
    const double x[NB] = {0.0, 3.0, 1.4}, y[NB] = {0.0, 0.2, 2.6};
    const double theta[NB] = {0.3, 2.0, -1.2}, b[NB] = {0.0, 0.2, -0.1};
    const double radius[NB] = {1.25, 1.25, 1.25};
    double rate = SHEAR;
    janus_params params;
    janus_options options;
    params.struct_size = sizeof params;
    check(janus_params_default(&params), "params_default");
    options.struct_size = sizeof options;
    check(janus_options_default(&options), "options_default");
    options.threads = atoi(argv[1]);
    if (argc == 5) {
        params.kbt = strtod(argv[3], NULL);
        options.thermal_seed = strtoll(argv[4], NULL, 10);
    }
    if (strcmp(argv[2], "callback") == 0) {
        options.flow = JANUS_FLOW_CALLBACK;
        options.flow_callback = shear;
        options.flow_user = &rate;
    } else {
        options.flow = JANUS_FLOW_SHEAR;
        options.shear_rate = SHEAR;
    }
    janus_simulation *sim = NULL;
    void *memory = NULL;
    if (strcmp(argv[2], "caller-memory") == 0) {
        size_t bytes;
        check(janus_simulation_workspace_size(&params, &options, NB, &bytes), "workspace_size");
        memory = malloc(bytes);
        check(janus_simulation_create_in(&params, &options, NB, x, y, theta, b, radius, memory,
                                         bytes, &sim), "create_in");
    } else {
        check(janus_simulation_create(&params, &options, NB, x, y, theta, b, radius, &sim),
              "create");
    }
    janus_step_report report;
    report.struct_size = sizeof report;
    check(janus_step_report_default(&report), "step_report_default");
    print(sim);
    for (int k = 0; k < STEPS; k++) {
        check(janus_simulation_step(sim, DT, &report), "step");
        print(sim);
    }
    janus_simulation_free(sim);
    free(memory);
    return 0;
}

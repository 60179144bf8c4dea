/* A C driver: a small suspension of Janus particles in a shear flow, stepped
 * and observed through include/janus.h.
 *
 *   cc examples/c/driver.c $(pkg-config --cflags --libs janus) -o driver
 *   ./driver [STEPS]  (LD_LIBRARY_PATH=PREFIX/lib if PREFIX is not a system path)
 *
 * STEPS: the number of steps of 0.01 ns (default 10).
 */
#include <stdio.h>
#include <stdlib.h>

#include "janus.h"

static void check(janus_status s, const char *what) {
    if (s != JANUS_STATUS_OK) {
        char detail[256];
        janus_last_error_message(detail, sizeof detail);
        fprintf(stderr, "%s: %s: %s\n", what, janus_status_message(s), detail);
        exit(1);
    }
}

int main(int argc, char **argv) {
    enum { NB = 4 };
    char *end = NULL;
    long steps = argc > 1 ? strtol(argv[1], &end, 10) : 10;
    if (argc > 2 || (end && *end) || steps < 0 || steps > 1000000) {
        fprintf(stderr, "usage: driver [STEPS], STEPS in 0..=1000000\n");
        return 2;
    }
    /* Separate arrays of NB values: centres (nm), director angles, shifts b, radii (nm). */
    const double x[NB] = {0.0, 2.7, 0.0, 2.7}, y[NB] = {0.0, 0.0, 2.7, 2.7};
    const double theta[NB] = {0.0, 3.14159, 1.5708, -1.5708}, b[NB] = {0, 0, 0, 0};
    const double radius[NB] = {1.25, 1.25, 1.25, 1.25};
    janus_params params;
    janus_options options;
    params.struct_size = sizeof params;
    check(janus_params_default(&params), "params");
    options.struct_size = sizeof options;
    check(janus_options_default(&options), "options");
    options.flow = JANUS_FLOW_SHEAR;
    options.shear_rate = 0.01; /* 1/ns */
    options.threads = 2;
    janus_simulation *sim;
    check(janus_simulation_create(&params, &options, NB, x, y, theta, b, radius, &sim), "create");
    printf("janus %s, ABI %u\n", janus_version(), janus_abi_version());
    janus_step_report report;
    report.struct_size = sizeof report;
    check(janus_step_report_default(&report), "report");
    for (long k = 0; k < steps; k++) check(janus_simulation_step(sim, 0.01, &report), "step");
    double fx[NB], fy[NB], tq[NB], vx[NB], vy[NB], om[NB], eh, er;
    check(janus_simulation_dynamics(sim, fx, fy, tq, vx, vy, om, &eh, &er), "dynamics");
    janus_diagnostics d;
    d.struct_size = sizeof d;
    check(janus_diagnostics_default(&d), "diagnostics");
    check(janus_simulation_diagnostics(sim, &d), "diagnostics");
    printf("after %ld steps: energy %.6f pN (hydrophobic %.6f), S2 %.4f, GMRES %lld + %lld iterations\n",
           steps, eh + er, eh, d.s2, (long long)report.hydrophobic_iterations,
           (long long)report.mobility_iterations);
    for (int i = 0; i < NB; i++)
        printf("particle %d: F = (%+.5f, %+.5f) pN, v = (%+.6f, %+.6f) nm/ns\n", i, fx[i], fy[i],
               vx[i], vy[i]);
    janus_simulation_free(sim);
    return 0;
}

/* A host code's loop through the step's parts, from the header alone: the
 * reference scene (three particles in shear, every effect on, N = 16) with
 * external forces EXT set by the host. Before every step it computes
 * F = (F_hydrophobic + F_repulsion) + F_external, T = T_hydrophobic + T_external
 * and their mobility, and checks (memcmp) that they are the forces, energies
 * and velocities of janus_simulation_dynamics; it prints, before the first
 * step and after each of STEPS steps, what scene.c prints, which
 * capi/tests/ffi.rs compares with the Rust API run with the same external
 * forces, bit for bit. It also calls every field entry, and feeds every new
 * entry bad input (NULL, NaN, inf, a bad struct_size), checking the status
 * and that nothing changed. Run under valgrind. Exit status 0 on success. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "janus.h"

#define NB 3
#define STEPS 4
#define DT 0.01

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

#define SAME(a, b, what)                                                                  \
    do {                                                                                  \
        if (memcmp((a), (b), sizeof(a)) != 0) {                                           \
            fprintf(stderr, "line %d: %s differ\n", __LINE__, what);                      \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

static const double X[NB] = {0.0, 3.0, 1.4}, Y[NB] = {0.0, 0.2, 2.6};
static const double THETA[NB] = {0.3, 2.0, -1.2}, B[NB] = {0.0, 0.2, -0.1};
static const double R[NB] = {1.25, 1.25, 1.25};
/* external fx, fy, torque (capi/tests/ffi.rs uses the same) */
static const double EXT[3][NB] = {{0.4, -1.1, 0.25}, {-0.7, 0.3, 0.9}, {0.2, 0.6, -0.5}};

/* forces fx fy torque, velocities vx vy omega, energies, positions */
struct observation {
    double d[6 * NB], e[2], s[3 * NB];
};

static struct observation observe(janus_simulation *sim) {
    struct observation o;
    double prev[3 * NB], time, pdt;
    int64_t steps, has;
    double *d = o.d;
    EXPECT(janus_simulation_dynamics(sim, d, d + NB, d + 2 * NB, d + 3 * NB, d + 4 * NB,
                                     d + 5 * NB, &o.e[0], &o.e[1]),
           JANUS_STATUS_OK);
    EXPECT(janus_simulation_get_state(sim, &time, &steps, o.s, o.s + NB, o.s + 2 * NB, &has,
                                      &pdt, prev, prev + NB, prev + 2 * NB),
           JANUS_STATUS_OK);
    return o;
}

static void print(const struct observation *o) {
    for (int k = 0; k < 6 * NB; k++) printf("%.17g\n", o->d[k]);
    printf("%.17g\n%.17g\n", o->e[0], o->e[1]);
    for (int k = 0; k < 3 * NB; k++) printf("%.17g\n", o->s[k]);
}

/* The parts, summed as the step sums them, against the dynamics. */
static void parts_against_dynamics(janus_simulation *sim) {
    double h[3][NB], r[3][NB], f[3 * NB], v[3 * NB], eh, er;
    janus_gmres_info hi, mi;
    hi.struct_size = sizeof hi;
    mi.struct_size = sizeof mi;
    EXPECT(janus_gmres_info_default(&hi), JANUS_STATUS_OK);
    EXPECT(janus_gmres_info_default(&mi), JANUS_STATUS_OK);
    EXPECT(janus_simulation_hydrophobic_forces(sim, h[0], h[1], h[2], &eh, &hi), JANUS_STATUS_OK);
    EXPECT(janus_simulation_repulsion_forces(sim, r[0], r[1], r[2], &er), JANUS_STATUS_OK);
    for (int i = 0; i < NB; i++) {
        f[i] = (h[0][i] + r[0][i]) + EXT[0][i];
        f[NB + i] = (h[1][i] + r[1][i]) + EXT[1][i];
        f[2 * NB + i] = h[2][i] + EXT[2][i];
    }
    EXPECT(janus_simulation_mobility(sim, f, f + NB, f + 2 * NB, v, v + NB, v + 2 * NB, &mi),
           JANUS_STATUS_OK);
    if (hi.iterations <= 0 || mi.iterations <= 0 || !(mi.residual < 1e-12)) {
        fprintf(stderr, "GMRES reports %lld %lld %g\n", (long long)hi.iterations,
                (long long)mi.iterations, mi.residual);
        failures++;
    }
    struct observation o = observe(sim);
    double forces[3 * NB], velocities[3 * NB], energies[2] = {eh, er};
    memcpy(forces, o.d, sizeof forces);
    memcpy(velocities, o.d + 3 * NB, sizeof velocities);
    SAME(forces, f, "forces");
    SAME(velocities, v, "velocities");
    SAME(energies, o.e, "energies");
}

/* Every field entry once: statuses, and finite values. */
static void fields(janus_simulation *sim) {
    int64_t n;
    double gtol, stol;
    EXPECT(janus_simulation_resolution(sim, &n, &gtol, &stol), JANUS_STATUS_OK);
    double *nodes = malloc(3 * NB * (size_t)n * sizeof(double));
    double tx[2] = {5.0, 1.5}, ty[2] = {4.0, -1.8}, g[8][2], s2[NB];
    int64_t near[NB];
    EXPECT(janus_simulation_boundary_normal_derivative(sim, nodes), JANUS_STATUS_OK);
    EXPECT(janus_simulation_densities(sim, nodes, nodes + NB * n, nodes + 2 * NB * n),
           JANUS_STATUS_OK);
    EXPECT(janus_simulation_order_parameter_gradient(sim, 2, tx, ty, g[0], g[1], g[2]),
           JANUS_STATUS_OK);
    EXPECT(janus_simulation_fluid_velocity_gradient(sim, 2, tx, ty, g[0], g[1], g[2], g[3],
                                                    g[4], g[5]),
           JANUS_STATUS_OK);
    EXPECT(janus_simulation_local_order(sim, s2, near), JANUS_STATUS_OK);
    for (int64_t k = 0; k < 3 * NB * n; k++)
        if (!isfinite(nodes[k])) failures++;
    for (int k = 0; k < 6; k++)
        if (!isfinite(g[k][0]) || !isfinite(g[k][1])) failures++;
    for (int i = 0; i < NB; i++)
        if (near[i] != NB - 1 || !(s2[i] >= -0.5 && s2[i] <= 1.0)) failures++;
    free(nodes);
}

/* Bad input at every new entry: a status, nothing written, nothing changed. */
static void bad_input(janus_simulation *sim) {
    struct observation before = observe(sim);
    double ok[NB] = {1.0, 1.0, 1.0}, nan_[NB] = {0.0, NAN, 0.0}, inf_[NB] = {0.0, 0.0, INFINITY};
    double out[6][NB], e = 7.0, kept[3][NB];
    for (int k = 0; k < 6; k++)
        for (int i = 0; i < NB; i++) out[k][i] = 7.0;
    double sentinel[6][NB];
    memcpy(sentinel, out, sizeof out);
    janus_gmres_info bad;
    bad.struct_size = 3;
    EXPECT(janus_simulation_set_external_forces(sim, nan_, ok, ok), JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_set_external_forces(sim, ok, inf_, ok), JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_set_external_forces(sim, ok, ok, NULL), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_set_external_forces(NULL, ok, ok, ok), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_get_external_forces(sim, out[0], NULL, out[2]),
           JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_hydrophobic_forces(sim, out[0], out[1], out[2], NULL, NULL),
           JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_hydrophobic_forces(sim, out[0], out[1], out[2], &e, &bad),
           JANUS_STATUS_BAD_STRUCT_SIZE);
    EXPECT(janus_simulation_repulsion_forces(sim, NULL, out[1], out[2], &e),
           JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_mobility(sim, ok, nan_, ok, out[3], out[4], out[5], NULL),
           JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_mobility(sim, ok, ok, inf_, out[3], out[4], out[5], NULL),
           JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_mobility(sim, ok, ok, ok, out[3], out[4], out[5], &bad),
           JANUS_STATUS_BAD_STRUCT_SIZE);
    EXPECT(janus_simulation_mobility(NULL, ok, ok, ok, out[3], out[4], out[5], NULL),
           JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_fluid_velocity_gradient(sim, -1, ok, ok, out[0], out[1], out[2],
                                                    out[3], out[4], out[5]),
           JANUS_STATUS_INVALID_PARAMETER);
    EXPECT(janus_simulation_order_parameter_gradient(sim, 1, nan_ + 1, ok, out[0], out[1],
                                                     out[2]),
           JANUS_STATUS_NON_FINITE);
    EXPECT(janus_simulation_boundary_normal_derivative(sim, NULL), JANUS_STATUS_NULL_POINTER);
    EXPECT(janus_simulation_densities(sim, NULL, out[0], NULL), JANUS_STATUS_INVALID_PARAMETER);
    EXPECT(janus_simulation_local_order(sim, out[0], NULL), JANUS_STATUS_NULL_POINTER);
    SAME(out, sentinel, "outputs after refused calls");
    if (e != 7.0) failures++;
    EXPECT(janus_simulation_get_external_forces(sim, kept[0], kept[1], kept[2]), JANUS_STATUS_OK);
    SAME(kept, EXT, "external forces after refused calls");
    struct observation after = observe(sim);
    SAME(after.d, before.d, "dynamics after refused calls");
    SAME(after.s, before.s, "state after refused calls");
}

int main(void) {
    janus_params p;
    janus_options o;
    p.struct_size = sizeof p;
    o.struct_size = sizeof o;
    EXPECT(janus_params_default(&p), JANUS_STATUS_OK);
    EXPECT(janus_options_default(&o), JANUS_STATUS_OK);
    o.flow = JANUS_FLOW_SHEAR;
    o.shear_rate = 0.05;
    janus_simulation *sim = NULL;
    EXPECT(janus_simulation_create(&p, &o, NB, X, Y, THETA, B, R, &sim), JANUS_STATUS_OK);
    if (!sim) return 1;
    EXPECT(janus_simulation_set_external_forces(sim, EXT[0], EXT[1], EXT[2]), JANUS_STATUS_OK);
    for (int k = 0; k <= STEPS; k++) {
        parts_against_dynamics(sim);
        struct observation now = observe(sim);
        print(&now);
        if (k < STEPS) EXPECT(janus_simulation_step(sim, DT, NULL), JANUS_STATUS_OK);
    }
    fields(sim);
    bad_input(sim);
    janus_simulation_free(sim);
    if (failures) fprintf(stderr, "%d failures\n", failures);
    return failures != 0;
}

/* A real host: Janus particles in LAMMPS. LAMMPS holds the six particles
 * (atom_style sphere, the directors as a per-atom property so that they are
 * dumped), adds forces of its own through two fixes, and writes the dump;
 * janus supplies the hydrophobic forces, the steric repulsion and the
 * mobility step (coupling.c).
 *
 * The scene: two rows of three particles, with many-body hydrodynamics, in a
 * channel 0 < y < 6.3 nm between two soft walls (fix wall/harmonic, ylo and
 * yhi), which the rows start just beyond the reach of (1.6 nm from the walls,
 * rc = 1.5 nm) and reach as they drift. A constant field pulls type 1 up and
 * type 2 down, +-5 pN, as an electric field pulls opposite charges
 * (fix addforce per type); the types alternate like a checkerboard, so the
 * field's forces sum to zero and nearly cancel between neighbours. Why
 * balanced: janus's fluid is the unbounded plane, where a net force has no
 * finite response (the Stokes paradox) and a row of particles under one
 * moves against it; the walls' forces are such net forces, so a longer run
 * carries the rows through the walls (at step 57) -- the coupling then stops
 * with "outside LAMMPS's box"; --free-draining runs stay in the channel.
 * (The walls sit at the box's edges, so that check refuses a particle
 * crossing a wall before LAMMPS would stop the process, "Particle on or
 * inside fix wall surface".)
 *
 * Units: LAMMPS `units nano` (nm, ns, attogram), whose force unit
 * attogram nm/ns^2 is exactly janus's pN: no conversion anywhere.
 *
 *   gcc -std=c11 -Iinclude examples/lammps/driver.c examples/lammps/coupling.c \
 *       target/release/libjanus.a $(pkg-config --cflags --libs liblammps) \
 *       -lpthread -ldl -lm -o janus-lammps
 *   ./janus-lammps               the coupled run: writes dump.janus, log.lammps
 *   ./janus-lammps --janus-only  the same run without LAMMPS, its fixes'
 *                                forces computed in C (fix_forces below)
 *   --free-draining              (with either) hydrodynamics off: each
 *                                particle moves with the isolated-disk
 *                                mobility, free of the Stokes paradox: the
 *                                rows stay in the channel (1000 steps tried)
 *
 * Both print `state STEP ID X Y THETA` every DUMP_EVERY steps (%.17g: the
 * doubles exactly); --janus-only also prints `force STEP ID FX FY`, the fixes'
 * forces at those positions. The two runs agree bit for bit: LAMMPS's fixes
 * and fix_forces do the same double operations in the same order, and janus
 * does the rest identically (capi/tests/lammps.rs checks this and reads the
 * dump back).
 */
#include <lammps/library.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "coupling.h"
#include "janus.h"

enum { NB = 6, STEPS = 50, DUMP_EVERY = 10 };
static const double DT = 0.05; /* ns */

/* The particles: centres (nm), directors (rad), janus's boundary shift b,
 * LAMMPS atom type (1: pulled up, 2: pulled down). Atom ID = index + 1. */
static const double X0[NB] = {-3.1, 0.0, 3.1, -3.1, 0.0, 3.1};
static const double Y0[NB] = {1.6, 1.6, 1.6, 4.7, 4.7, 4.7};
static const double THETA0[NB] = {1.2, 1.6, 1.9, -1.3, -1.5, -1.8};
static const double B0[NB] = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
static const int TYPE[NB] = {2, 1, 2, 1, 2, 1};
static const double RADIUS = 1.25; /* nm */

/* LAMMPS's fixes. */
static const double FIELD = 5.0;       /* pN: +y on type 1, -y on type 2 */
static const double CHANNEL = 6.3;     /* nm: walls at y = 0 and y = CHANNEL */
static const double WALL_K = 20.0;     /* pN/nm: E = K (rc - d)^2 for d < rc */
static const double WALL_CUTOFF = 1.5; /* nm: rc, from the wall to the centre */

/* Stops the driver on a failed janus call, with janus's detail. */
static void check(janus_status s, const char *what) {
    if (s != JANUS_STATUS_OK) {
        char detail[256];
        janus_last_error_message(detail, sizeof detail);
        fprintf(stderr, "%s: %s: %s\n", what, janus_status_message(s), detail);
        exit(1);
    }
}

/* Stops the driver on a failed coupling call, with the coupling's detail. */
static void check_coupling(janus_status s, const char *what) {
    if (s != JANUS_STATUS_OK) {
        fprintf(stderr, "%s: %s\n", what, coupling_error_message());
        exit(1);
    }
}

/* The LAMMPS input of the scene, given to LAMMPS line by line. */
static void *open_lammps(void) {
    char *args[] = {"janus-lammps", "-log", "log.lammps", "-screen", "none", "-nocite"};
    void *lmp = lammps_open_no_mpi(6, args, NULL);
    char line[256];
    lammps_commands_string(lmp, "units nano\n"
                                "dimension 2\n"
                                "boundary f f p\n"
                                "atom_style sphere\n"
                                "atom_modify map array\n");
    snprintf(line, sizeof line, "region box block -20 20 0 %.17g -0.5 0.5", CHANNEL);
    lammps_command(lmp, line);
    lammps_command(lmp, "create_box 2 box");
    /* The director angle theta and janus's b as per-atom properties. */
    lammps_command(lmp, "fix janus all property/atom d_theta d_b");
    for (int i = 0; i < NB; i++) {
        snprintf(line, sizeof line, "create_atoms %d single %.17g %.17g 0 units box", TYPE[i],
                 X0[i], Y0[i]);
        lammps_command(lmp, line);
        snprintf(line, sizeof line, "set atom %d diameter %.17g d_theta %.17g d_b %.17g", i + 1,
                 2.0 * RADIUS, THETA0[i], B0[i]);
        lammps_command(lmp, line);
    }
    /* No pair forces from LAMMPS (janus's repulsion keeps the particles
     * apart), no time integration (janus moves the atoms): LAMMPS's forces
     * are exactly its fixes'. */
    lammps_commands_string(lmp, "pair_style zero 1.0\n"
                                "pair_coeff * *\n"
                                "group up type 1\n"
                                "group down type 2\n");
    snprintf(line, sizeof line, "fix up up addforce 0.0 %.17g 0.0", FIELD);
    lammps_command(lmp, line);
    snprintf(line, sizeof line, "fix down down addforce 0.0 %.17g 0.0", -FIELD);
    lammps_command(lmp, line);
    snprintf(line, sizeof line,
             "fix walls all wall/harmonic ylo 0.0 %.17g 0.0 %.17g yhi %.17g %.17g 0.0 %.17g "
             "units box",
             WALL_K, WALL_CUTOFF, CHANNEL, WALL_K, WALL_CUTOFF);
    lammps_command(lmp, line);
    snprintf(line, sizeof line, "dump frames all custom %d dump.janus id type x y d_theta fx fy",
             DUMP_EVERY);
    lammps_command(lmp, line);
    lammps_command(lmp, "dump_modify frames sort id format float %.17g");
    return lmp;
}

/* The fixes' forces at (x, y), as LAMMPS computes them: f = 0 (pair_style
 * zero); fix addforce, `f += value` (FixAddForce::post_force); then fix
 * wall/harmonic, wall by wall in the order given (ylo, yhi), as
 * FixWallHarmonic::wall_particle: `delta` from the wall to the centre, and
 * if 0 < delta < rc, `f -= side * 2.0 * K * (rc - delta)` with side -1 for
 * a lo wall and +1 for a hi wall. Same operations, same order: same bits. */
static void fix_forces(const double *x, const double *y, double *fx, double *fy, double *torque) {
    (void)x;
    for (int i = 0; i < NB; i++) {
        fx[i] = 0.0;
        fy[i] = 0.0;
        torque[i] = 0.0;
        fy[i] += TYPE[i] == 1 ? FIELD : -FIELD;
        const struct {
            int side;
            double delta;
        } walls[2] = {{-1, y[i] - 0.0}, {1, CHANNEL - y[i]}};
        for (int w = 0; w < 2; w++) {
            double delta = walls[w].delta;
            if (delta >= WALL_CUTOFF || delta <= 0.0) continue;
            double dr = WALL_CUTOFF - delta;
            double fwall = walls[w].side * 2.0 * WALL_K * dr;
            fy[i] -= fwall;
        }
    }
}

static void print_state(janus_simulation *sim, int step, int forces) {
    double time, previous_dt, x[NB], y[NB], theta[NB], vx[NB], vy[NB], omega[NB];
    int64_t steps, has_previous;
    check(janus_simulation_get_state(sim, &time, &steps, x, y, theta, &has_previous,
                                     &previous_dt, vx, vy, omega),
          "janus_simulation_get_state");
    for (int i = 0; i < NB; i++)
        printf("state %d %d %.17g %.17g %.17g\n", step, i + 1, x[i], y[i], theta[i]);
    if (!forces) return;
    double fx[NB], fy[NB], torque[NB];
    fix_forces(x, y, fx, fy, torque);
    for (int i = 0; i < NB; i++) printf("force %d %d %.17g %.17g\n", step, i + 1, fx[i], fy[i]);
}

/* The paper's parameters and the default options (one thread), with
 * many-body hydrodynamics or free draining. */
static void options(janus_params *params, janus_options *opts, int hydrodynamics) {
    params->struct_size = sizeof *params;
    opts->struct_size = sizeof *opts;
    check(janus_params_default(params), "janus_params_default");
    check(janus_options_default(opts), "janus_options_default");
    opts->hydrodynamics = hydrodynamics;
}

/* The coupled run: LAMMPS owns the particles, janus steps them. */
static void coupled(int hydrodynamics) {
    janus_params params;
    janus_options opts;
    options(&params, &opts, hydrodynamics);
    void *lmp = open_lammps();
    struct coupling *c;
    check_coupling(coupling_create(lmp, &params, &opts, &c), "coupling_create");
    for (int step = 0; step <= STEPS; step++) {
        if (step % DUMP_EVERY == 0) print_state(coupling_simulation(c), step, 0);
        if (step < STEPS) check_coupling(coupling_step(c, DT), "coupling_step");
    }
    printf("coupled run: %d particles, %d steps of %g ns; LAMMPS wrote dump.janus and "
           "log.lammps\n",
           NB, STEPS, DT);
    coupling_free(c);
    lammps_close(lmp);
}

/* The same run with janus alone, the fixes' forces computed by fix_forces. */
static void janus_only(int hydrodynamics) {
    janus_params params;
    janus_options opts;
    options(&params, &opts, hydrodynamics);
    double radius[NB], x[NB], y[NB], theta[NB], vx[NB], vy[NB], omega[NB];
    for (int i = 0; i < NB; i++) radius[i] = RADIUS;
    janus_simulation *sim;
    check(janus_simulation_create(&params, &opts, NB, X0, Y0, THETA0, B0, radius, &sim),
          "janus_simulation_create");
    for (int step = 0; step <= STEPS; step++) {
        if (step % DUMP_EVERY == 0) print_state(sim, step, 1);
        if (step == STEPS) break;
        double time, previous_dt, fx[NB], fy[NB], torque[NB];
        int64_t steps, has_previous;
        check(janus_simulation_get_state(sim, &time, &steps, x, y, theta, &has_previous,
                                         &previous_dt, vx, vy, omega),
              "janus_simulation_get_state");
        fix_forces(x, y, fx, fy, torque);
        check(janus_simulation_set_external_forces(sim, fx, fy, torque),
              "janus_simulation_set_external_forces");
        check(janus_simulation_step(sim, DT, NULL), "janus_simulation_step");
    }
    printf("janus-only run: %d particles, %d steps of %g ns\n", NB, STEPS, DT);
    janus_simulation_free(sim);
}

int main(int argc, char **argv) {
    int alone = 0, hydrodynamics = 1;
    for (int k = 1; k < argc; k++) {
        if (strcmp(argv[k], "--janus-only") == 0) {
            alone = 1;
        } else if (strcmp(argv[k], "--free-draining") == 0) {
            hydrodynamics = 0;
        } else {
            fprintf(stderr, "usage: %s [--janus-only] [--free-draining]\n", argv[0]);
            return 2;
        }
    }
    if (alone)
        janus_only(hydrodynamics);
    else
        coupled(hydrodynamics);
    return 0;
}

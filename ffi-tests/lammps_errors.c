/* Bad input at the LAMMPS coupling (examples/lammps/coupling.c): a LAMMPS
 * that is set up wrongly, or whose atoms stop matching janus's particles,
 * gets a status and a message naming the problem, and changes nothing:
 * after each refused step janus's state and external forces are bit for bit
 * what they were, LAMMPS's atoms are where they were, and the coupling then
 * steps to exactly where a twin coupling that never saw a bad input steps
 * (and takes over atoms that LAMMPS moved). Run by capi/tests/lammps.rs
 * under valgrind. Exit status 0 on success; each failure
 * prints its line. */
#include <lammps/library.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "coupling.h"
#include "janus.h"

#define NB 3
static const double DT = 0.01;

static int failures = 0;

#define EXPECT(call, status, words)                                                       \
    do {                                                                                  \
        janus_status got_ = (call);                                                       \
        if (got_ != (status) || strstr(coupling_error_message(), (words)) == NULL) {      \
            fprintf(stderr, "line %d: %s gave %d (%s), expected %s and a message with "   \
                            "'%s'\n",                                                     \
                    __LINE__, #call, (int)got_, coupling_error_message(), #status, words); \
            failures++;                                                                   \
        }                                                                                 \
    } while (0)

#define REQUIRE(cond)                                                         \
    do {                                                                      \
        if (!(cond)) {                                                        \
            fprintf(stderr, "line %d: %s is false: %s\n", __LINE__, #cond,    \
                    coupling_error_message());                                \
            failures++;                                                       \
        }                                                                     \
    } while (0)

/* A LAMMPS scene of NB particles with `units`, `boundary`, `atom_style`,
 * and the property fix unless `properties` is 0; `atoms` of them created. */
static void *scene(const char *units, const char *boundary, const char *style, int properties,
                   int atoms) {
    static const double X[NB] = {0.0, 3.0, 1.4}, Y[NB] = {5.0, 5.2, 7.6};
    static const double THETA[NB] = {0.3, 2.0, -1.2}, B[NB] = {0.0, 0.2, -0.1};
    char *args[] = {"lammps_errors", "-log", "none", "-screen", "none", "-nocite"};
    void *lmp = lammps_open_no_mpi(6, args, NULL);
    char line[256];
    snprintf(line, sizeof line, "units %s\ndimension 2\nboundary %s\natom_style %s\n", units,
             boundary, style);
    lammps_commands_string(lmp, line);
    lammps_commands_string(lmp, "atom_modify map array\n"
                                "region box block -20 20 0 20 -0.5 0.5\n"
                                "create_box 1 box\n");
    if (properties) lammps_command(lmp, "fix janus all property/atom d_theta d_b");
    for (int i = 0; i < atoms; i++) {
        snprintf(line, sizeof line, "create_atoms 1 single %.17g %.17g 0 units box", X[i], Y[i]);
        lammps_command(lmp, line);
        if (!properties) continue;
        snprintf(line, sizeof line, "set atom %d diameter 2.5 d_theta %.17g d_b %.17g", i + 1,
                 THETA[i], B[i]);
        lammps_command(lmp, line);
    }
    lammps_commands_string(lmp, "pair_style zero 1.0\n"
                                "pair_coeff * *\n"
                                "fix field all addforce 0.5 -1.0 0.0\n");
    return lmp;
}

static void *good_scene(void) { return scene("nano", "f f p", "sphere", 1, NB); }

/* janus's state and external forces, and LAMMPS's positions and directors
 * (room for one atom more than janus has: LAMMPS writes all of its atoms). */
struct observed {
    double time, pdt, state[6 * NB], external[3 * NB];
    double lammps_x[3 * (NB + 1)], lammps_theta[NB + 1];
    int64_t steps, has;
};

static void observe(struct coupling *c, void *lmp, struct observed *o) {
    memset(o, 0, sizeof *o);
    janus_simulation *sim = coupling_simulation(c);
    double *s = o->state, *e = o->external;
    REQUIRE(janus_simulation_get_state(sim, &o->time, &o->steps, s, s + NB, s + 2 * NB, &o->has,
                                       &o->pdt, s + 3 * NB, s + 4 * NB,
                                       s + 5 * NB) == JANUS_STATUS_OK);
    REQUIRE(janus_simulation_get_external_forces(sim, e, e + NB, e + 2 * NB) == JANUS_STATUS_OK);
    lammps_gather_atoms(lmp, "x", 1, 3, o->lammps_x);
    lammps_gather_atoms(lmp, "d_theta", 1, 1, o->lammps_theta);
}

static int same(const struct observed *a, const struct observed *b) {
    return memcmp(a, b, sizeof *a) == 0;
}

/* Puts LAMMPS's atoms back where `o` saw them (bit for bit). */
static void put_back(void *lmp, struct observed *o) {
    lammps_scatter_atoms(lmp, "x", 1, 3, o->lammps_x);
    lammps_scatter_atoms(lmp, "d_theta", 1, 1, o->lammps_theta);
}

/* A refused step changes neither janus nor LAMMPS's atoms. */
#define REFUSED(c, lmp, status, words)                     \
    do {                                                   \
        struct observed before_, after_;                   \
        observe((c), (lmp), &before_);                     \
        EXPECT(coupling_step((c), DT), status, words);     \
        observe((c), (lmp), &after_);                      \
        REQUIRE(same(&before_, &after_));                  \
    } while (0)

/* The paper's parameters; free draining, so that a force along x moves the
 * particles along x (see the Stokes paradox in examples/lammps/driver.c). */
static void defaults(janus_params *p, janus_options *o) {
    p->struct_size = sizeof *p;
    o->struct_size = sizeof *o;
    REQUIRE(janus_params_default(p) == JANUS_STATUS_OK);
    REQUIRE(janus_options_default(o) == JANUS_STATUS_OK);
    o->hydrodynamics = 0;
}

static void refused_setups(void) {
    janus_params p;
    janus_options o;
    defaults(&p, &o);
    struct coupling *c = NULL;
    void *lmp = good_scene();
    EXPECT(coupling_create(NULL, &p, &o, &c), JANUS_STATUS_NULL_POINTER, "NULL");
    EXPECT(coupling_create(lmp, NULL, &o, &c), JANUS_STATUS_NULL_POINTER, "NULL");
    EXPECT(coupling_step(NULL, DT), JANUS_STATUS_NULL_POINTER, "NULL");
    coupling_free(NULL);
    lammps_close(lmp);
    struct {
        void *lmp;
        janus_status status;
        const char *words;
    } bad[] = {
        {scene("lj", "f f p", "sphere", 1, NB), JANUS_STATUS_INVALID_PARAMETER, "units nano"},
        {scene("nano", "p f p", "sphere", 1, NB), JANUS_STATUS_INVALID_PARAMETER,
         "boundary f f p"},
        {scene("nano", "f f p", "atomic", 0, NB), JANUS_STATUS_INVALID_PARAMETER,
         "atom_style sphere"},
        {scene("nano", "f f p", "sphere", 0, NB), JANUS_STATUS_INVALID_PARAMETER,
         "property/atom d_theta d_b"},
        {scene("nano", "f f p", "sphere", 1, 0), JANUS_STATUS_NO_PARTICLES, "no atoms"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        c = NULL;
        EXPECT(coupling_create(bad[k].lmp, &p, &o, &c), bad[k].status, bad[k].words);
        REQUIRE(c == NULL);
        lammps_close(bad[k].lmp);
    }
    /* janus's own refusal of LAMMPS's particles: two atoms overlap. */
    lmp = good_scene();
    lammps_command(lmp, "set atom 2 x 1.0 y 5.0");
    EXPECT(coupling_create(lmp, &p, &o, &c), JANUS_STATUS_OVERLAP, "overlap");
    lammps_close(lmp);
}

int main(void) {
    refused_setups();
    janus_params p;
    janus_options o;
    defaults(&p, &o);
    void *lmp = good_scene(), *twin_lmp = good_scene();
    struct coupling *c = NULL, *twin = NULL;
    EXPECT(coupling_create(lmp, &p, &o, &c), JANUS_STATUS_OK, "");
    EXPECT(coupling_create(twin_lmp, &p, &o, &twin), JANUS_STATUS_OK, "");
    if (c == NULL || twin == NULL) return 1;
    EXPECT(coupling_step(c, DT), JANUS_STATUS_OK, "");
    EXPECT(coupling_step(twin, DT), JANUS_STATUS_OK, "");

    /* A bad time step. */
    EXPECT(coupling_step(c, 0.0), JANUS_STATUS_NON_POSITIVE, "dt");
    EXPECT(coupling_step(c, NAN), JANUS_STATUS_NON_FINITE, "dt");

    /* LAMMPS's atom count differs from janus's: an atom is added, then
     * removed again. */
    lammps_command(lmp, "create_atoms 1 single 10 10 0 units box");
    REFUSED(c, lmp, JANUS_STATUS_LENGTH_MISMATCH, "LAMMPS has 4 atoms, the janus simulation 3");
    lammps_commands_string(lmp, "group extra id 4\ndelete_atoms group extra\n");

    /* A LAMMPS force that is not finite. */
    lammps_commands_string(lmp, "variable big equal 1e308*10\n"
                                "fix infinite all addforce 0.0 v_big 0.0\n");
    REFUSED(c, lmp, JANUS_STATUS_NON_FINITE, "per-atom 'f'");
    lammps_command(lmp, "unfix infinite");

    /* LAMMPS moved the atoms (janus takes them over) near the box's edge,
     * and a strong field would carry them out of the box. */
    struct observed saved;
    observe(c, lmp, &saved);
    lammps_commands_string(lmp, "displace_atoms all move 16.9 0.0 0.0 units box\n"
                                "fix out all addforce 1000.0 0.0 0.0\n");
    REFUSED(c, lmp, JANUS_STATUS_INVALID_PARAMETER, "outside LAMMPS's box");
    lammps_command(lmp, "unfix out");
    put_back(lmp, &saved);

    /* LAMMPS moved an atom onto another: janus refuses to take it over. */
    lammps_command(lmp, "set atom 2 x 0.5 y 5.0");
    REFUSED(c, lmp, JANUS_STATUS_OVERLAP, "overlap");
    put_back(lmp, &saved);

    /* After all these, one more step: the same as the twin's, bit for bit.
     * Both LAMMPS move their atoms first, which janus takes over. */
    const char *shift = "displace_atoms all move 0.25 0.0 0.0 units box";
    lammps_command(lmp, shift);
    lammps_command(twin_lmp, shift);
    EXPECT(coupling_step(c, DT), JANUS_STATUS_OK, "");
    EXPECT(coupling_step(twin, DT), JANUS_STATUS_OK, "");
    struct observed a, b;
    observe(c, lmp, &a);
    observe(twin, twin_lmp, &b);
    REQUIRE(same(&a, &b));
    for (int i = 0; i < NB; i++) REQUIRE(fabs(a.state[i] - saved.state[i] - 0.25) < 0.01);
    REQUIRE(a.external[NB] == -1.0 && a.external[0] == 0.5 && a.steps == 2);

    /* Atom IDs that are not 1..n: atom 2 replaced by a new atom (ID 4). */
    lammps_commands_string(lmp, "group two id 2\n"
                                "delete_atoms group two compress no\n"
                                "create_atoms 1 single 3.0 10.0 0 units box\n");
    REFUSED(c, lmp, JANUS_STATUS_INVALID_PARAMETER, "atom ID 4 is outside 1..3");

    coupling_free(c);
    coupling_free(twin);
    lammps_close(lmp);
    lammps_close(twin_lmp);
    if (failures) {
        fprintf(stderr, "%d failures\n", failures);
        return 1;
    }
    printf("all refusals as documented\n");
    return 0;
}

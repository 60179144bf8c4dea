/* coupling.c -- janus as a component of LAMMPS: see coupling.h for who does
 * what and for the steps of coupling_step. */
#include "coupling.h"

#include <lammps/library.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* janus's state as janus_simulation_get_state reads it and
 * janus_simulation_set_state restores it, with its external forces. */
struct snapshot {
    double time, previous_dt;
    int64_t steps, has_previous;
    double *x, *y, *theta, *vx, *vy, *omega; /* nb each */
    double *fx, *fy, *torque;                /* nb each: the external forces */
};
enum { SNAPSHOT_ARRAYS = 9 };

struct coupling {
    void *lammps;
    janus_simulation *sim;
    int64_t nb;
    /* One of LAMMPS's per-atom 3-vectors (x, f, torque): 3 nb doubles, atom
     * ID i + 1 at [3 i, 3 i + 3). LAMMPS is 3D even with dimension 2. */
    double *vec3;
    /* LAMMPS's positions, directors, forces and torques in janus's layout
     * (particle i = atom ID i + 1): nb doubles each. */
    double *x, *y, *theta, *fx, *fy, *torque;
    struct snapshot start; /* janus before the step: restored when it fails */
    struct snapshot after; /* janus after it: what goes back to LAMMPS */
};

static _Thread_local char message[512];

const char *coupling_error_message(void) { return message; }

static janus_status fail(janus_status status, const char *format, ...) {
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    return status;
}

/* A janus call's failure, with janus's own detail. */
static janus_status janus_failed(janus_status status, const char *call) {
    char detail[256];
    janus_last_error_message(detail, sizeof detail);
    return fail(status, "%s: %s: %s", call, janus_status_message(status), detail);
}

/* LAMMPS's settings the coupling relies on (coupling.h), each named. */
static janus_status check_setup(void *lmp) {
    const char *units = lammps_extract_global(lmp, "units");
    if (!lammps_extract_setting(lmp, "box_exist"))
        return fail(JANUS_STATUS_INVALID_PARAMETER, "LAMMPS has no box yet (create_box)");
    if (units == NULL || strcmp(units, "nano") != 0)
        return fail(JANUS_STATUS_INVALID_PARAMETER,
                    "LAMMPS units are '%s', the coupling needs 'units nano' (nm, ns, pN)",
                    units ? units : "?");
    if (lammps_extract_setting(lmp, "dimension") != 2)
        return fail(JANUS_STATUS_INVALID_PARAMETER, "LAMMPS needs 'dimension 2'");
    if (lammps_extract_setting(lmp, "world_size") != 1)
        return fail(JANUS_STATUS_INVALID_PARAMETER, "the coupling runs LAMMPS on one MPI rank");
    if (!lammps_extract_setting(lmp, "radius_flag") || !lammps_extract_setting(lmp, "torque_flag"))
        return fail(JANUS_STATUS_INVALID_PARAMETER,
                    "LAMMPS atoms need a radius and a torque: 'atom_style sphere'");
    if (!lammps_extract_atom(lmp, "d_theta") || !lammps_extract_atom(lmp, "d_b"))
        return fail(JANUS_STATUS_INVALID_PARAMETER,
                    "LAMMPS atoms need the directors and shifts: "
                    "'fix ID all property/atom d_theta d_b'");
    double lo[3], hi[3], xy, yz, xz;
    int periodic[3], changes;
    lammps_extract_box(lmp, lo, hi, &xy, &yz, &xz, periodic, &changes);
    if (periodic[0] || periodic[1])
        return fail(JANUS_STATUS_INVALID_PARAMETER,
                    "LAMMPS's box is periodic in x or y; janus's plane is unbounded: "
                    "'boundary f f p'");
    return JANUS_STATUS_OK;
}

/* LAMMPS still holds janus's nb particles, with atom IDs 1..nb (what
 * lammps_gather_atoms and lammps_scatter_atoms order by). */
static janus_status check_atoms(void *lmp, int64_t nb) {
    double natoms = lammps_get_natoms(lmp);
    if (natoms != (double)nb)
        return fail(JANUS_STATUS_LENGTH_MISMATCH,
                    "LAMMPS has %.0f atoms, the janus simulation %lld particles", natoms,
                    (long long)nb);
    int nlocal = lammps_extract_setting(lmp, "nlocal");
    int wide = lammps_extract_setting(lmp, "tagint") == 8;
    const void *ids = lammps_extract_atom(lmp, "id");
    for (int i = 0; i < nlocal; i++) {
        int64_t id = wide ? ((const int64_t *)ids)[i] : ((const int *)ids)[i];
        if (id < 1 || id > nb)
            return fail(JANUS_STATUS_INVALID_PARAMETER,
                        "LAMMPS atom ID %lld is outside 1..%lld: the coupling matches atoms "
                        "and particles by ID (reset_atom_ids renumbers them)",
                        (long long)id, (long long)nb);
    }
    return JANUS_STATUS_OK;
}

/* LAMMPS's per-atom quantity `name` with `count` values per atom, by atom
 * ID, into data[0 .. count nb). The buffer is filled with NaN first:
 * lammps_gather_atoms leaves it untouched when it fails (it only warns in
 * LAMMPS's log), so a failure shows as a non-finite value. */
static janus_status gather(void *lmp, const char *name, int count, double *data, int64_t nb) {
    for (int64_t k = 0; k < count * nb; k++) data[k] = NAN;
    /* library.h of this LAMMPS takes `char *`; the name is only read. */
    lammps_gather_atoms(lmp, (char *)name, 1, count, data);
    for (int64_t k = 0; k < count * nb; k++)
        if (!isfinite(data[k]))
            return fail(JANUS_STATUS_NON_FINITE,
                        "LAMMPS's per-atom '%s' of atom %lld is not finite (or could not be "
                        "gathered: see LAMMPS's log)",
                        name, (long long)(k / count + 1));
    return JANUS_STATUS_OK;
}

/* Component `component` of LAMMPS's per-atom 3-vector `name`. */
static janus_status gather_component(struct coupling *c, const char *name, int component,
                                     double *out) {
    janus_status s = gather(c->lammps, name, 3, c->vec3, c->nb);
    for (int64_t i = 0; s == JANUS_STATUS_OK && i < c->nb; i++) out[i] = c->vec3[3 * i + component];
    return s;
}

static janus_status read_positions(struct coupling *c) {
    janus_status s = gather_component(c, "x", 0, c->x);
    if (s == JANUS_STATUS_OK) s = gather_component(c, "x", 1, c->y);
    if (s == JANUS_STATUS_OK) s = gather(c->lammps, "d_theta", 1, c->theta, c->nb);
    return s;
}

/* LAMMPS's forces (x, y) and torques (z) as they stand after its last run. */
static janus_status read_forces(struct coupling *c) {
    janus_status s = gather_component(c, "f", 0, c->fx);
    if (s == JANUS_STATUS_OK) s = gather_component(c, "f", 1, c->fy);
    if (s == JANUS_STATUS_OK) s = gather_component(c, "torque", 2, c->torque);
    return s;
}

static janus_status snapshot_read(janus_simulation *sim, struct snapshot *s) {
    janus_status st = janus_simulation_get_state(sim, &s->time, &s->steps, s->x, s->y, s->theta,
                                                 &s->has_previous, &s->previous_dt, s->vx, s->vy,
                                                 s->omega);
    if (st != JANUS_STATUS_OK) return janus_failed(st, "janus_simulation_get_state");
    st = janus_simulation_get_external_forces(sim, s->fx, s->fy, s->torque);
    return st == JANUS_STATUS_OK ? st : janus_failed(st, "janus_simulation_get_external_forces");
}

/* Puts janus back to `s` (after a failed step). Restoring what
 * janus_simulation_get_state read cannot fail, so the status is not kept. */
static void snapshot_restore(janus_simulation *sim, const struct snapshot *s) {
    janus_simulation_set_state(sim, s->time, s->steps, s->x, s->y, s->theta, s->has_previous,
                               s->previous_dt, s->vx, s->vy, s->omega);
    janus_simulation_set_external_forces(sim, s->fx, s->fy, s->torque);
}

/* Janus's new positions must lie strictly inside LAMMPS's (fixed) box:
 * LAMMPS would lose an atom outside it and stop the process. */
static janus_status check_inside_box(struct coupling *c, const struct snapshot *s) {
    double lo[3], hi[3], xy, yz, xz;
    int periodic[3], changes;
    lammps_extract_box(c->lammps, lo, hi, &xy, &yz, &xz, periodic, &changes);
    for (int64_t i = 0; i < c->nb; i++)
        if (!(s->x[i] > lo[0] && s->x[i] < hi[0] && s->y[i] > lo[1] && s->y[i] < hi[1]))
            return fail(JANUS_STATUS_INVALID_PARAMETER,
                        "janus would move particle %lld (atom ID %lld) to (%g, %g) nm, outside "
                        "LAMMPS's box [%g, %g] x [%g, %g]",
                        (long long)i, (long long)i + 1, s->x[i], s->y[i], lo[0], hi[0], lo[1],
                        hi[1]);
    return JANUS_STATUS_OK;
}

/* Scatters janus's new positions and directors into LAMMPS (z stays 0). */
static void write_positions(struct coupling *c, const struct snapshot *s) {
    for (int64_t i = 0; i < c->nb; i++) {
        c->vec3[3 * i] = s->x[i];
        c->vec3[3 * i + 1] = s->y[i];
        c->vec3[3 * i + 2] = 0.0;
    }
    lammps_scatter_atoms(c->lammps, "x", 1, 3, c->vec3);
    lammps_scatter_atoms(c->lammps, "d_theta", 1, 1, s->theta);
}

static int same(const double *a, const double *b, int64_t n) {
    return memcmp(a, b, (size_t)n * sizeof *a) == 0;
}

janus_status coupling_step(struct coupling *c, double dt) {
    if (c == NULL) return fail(JANUS_STATUS_NULL_POINTER, "coupling_step: c is NULL");
    if (!isfinite(dt) || dt <= 0.0)
        return fail(isfinite(dt) ? JANUS_STATUS_NON_POSITIVE : JANUS_STATUS_NON_FINITE,
                    "coupling_step: dt = %g ns must be finite and positive", dt);
    /* 1. LAMMPS still holds janus's particles. */
    janus_status s = check_atoms(c->lammps, c->nb);
    if (s != JANUS_STATUS_OK) return s;
    s = snapshot_read(c->sim, &c->start);
    if (s != JANUS_STATUS_OK) return s;
    /* 2. LAMMPS's positions are the truth: janus takes over any change. */
    s = read_positions(c);
    if (s != JANUS_STATUS_OK) return s;
    int moved = !same(c->x, c->start.x, c->nb) || !same(c->y, c->start.y, c->nb) ||
                !same(c->theta, c->start.theta, c->nb);
    if (moved) {
        s = janus_simulation_set_state(c->sim, c->start.time, c->start.steps, c->x, c->y,
                                       c->theta, c->start.has_previous, c->start.previous_dt,
                                       c->start.vx, c->start.vy, c->start.omega);
        if (s != JANUS_STATUS_OK) return janus_failed(s, "janus_simulation_set_state");
    }
    /* 3. LAMMPS's forces and torques at these positions: its pair style and
     * every fix's post_force, then f and torque are read. */
    lammps_command(c->lammps, "run 0 post no");
    s = read_forces(c);
    /* 4. janus: hydrophobic forces + repulsion + LAMMPS's forces -> mobility -> step. */
    if (s == JANUS_STATUS_OK) {
        s = janus_simulation_set_external_forces(c->sim, c->fx, c->fy, c->torque);
        if (s != JANUS_STATUS_OK) s = janus_failed(s, "janus_simulation_set_external_forces");
    }
    if (s == JANUS_STATUS_OK) {
        s = janus_simulation_step(c->sim, dt, NULL);
        if (s != JANUS_STATUS_OK) s = janus_failed(s, "janus_simulation_step");
    }
    if (s == JANUS_STATUS_OK) s = snapshot_read(c->sim, &c->after);
    if (s == JANUS_STATUS_OK) s = check_inside_box(c, &c->after);
    if (s != JANUS_STATUS_OK) {
        snapshot_restore(c->sim, &c->start);
        return s;
    }
    /* 5. The new positions back to LAMMPS; its clock advances by dt and its
     * output is written there. No integrator is defined: LAMMPS moves
     * nothing, and its forces at the new positions are what the next step's
     * `run 0` recomputes. */
    write_positions(c, &c->after);
    char command[64];
    snprintf(command, sizeof command, "timestep %.17g", dt);
    lammps_command(c->lammps, command);
    lammps_command(c->lammps, "run 1 pre no post no");
    return JANUS_STATUS_OK;
}

/* Points the snapshot's arrays into memory[0 .. SNAPSHOT_ARRAYS nb). */
static void snapshot_place(struct snapshot *s, double *memory, int64_t nb) {
    double **arrays[SNAPSHOT_ARRAYS] = {&s->x,     &s->y,  &s->theta, &s->vx,    &s->vy,
                                        &s->omega, &s->fx, &s->fy,    &s->torque};
    for (int k = 0; k < SNAPSHOT_ARRAYS; k++) *arrays[k] = memory + k * nb;
}

janus_status coupling_create(void *lammps, const janus_params *params,
                             const janus_options *options, struct coupling **out) {
    if (lammps == NULL || params == NULL || options == NULL || out == NULL)
        return fail(JANUS_STATUS_NULL_POINTER, "coupling_create: a pointer argument is NULL");
    janus_status s = check_setup(lammps);
    if (s != JANUS_STATUS_OK) return s;
    double natoms = lammps_get_natoms(lammps);
    if (natoms < 1.0)
        return fail(JANUS_STATUS_NO_PARTICLES, "LAMMPS has no atoms (create_atoms, read_data)");
    int64_t nb = (int64_t)natoms;
    s = check_atoms(lammps, nb);
    if (s != JANUS_STATUS_OK) return s;
    /* vec3, six particle arrays, two snapshots, and radius and b for the creation. */
    size_t doubles = (size_t)nb * (3 + 6 + 2 * SNAPSHOT_ARRAYS + 2);
    struct coupling *c = calloc(1, sizeof *c);
    double *memory = malloc(doubles * sizeof *memory);
    if (c == NULL || memory == NULL) {
        free(c);
        free(memory);
        return fail(JANUS_STATUS_OUT_OF_MEMORY, "coupling_create: out of memory");
    }
    c->lammps = lammps;
    c->nb = nb;
    c->vec3 = memory;
    double **arrays[6] = {&c->x, &c->y, &c->theta, &c->fx, &c->fy, &c->torque};
    for (int k = 0; k < 6; k++) *arrays[k] = memory + (3 + k) * nb;
    snapshot_place(&c->start, memory + 9 * nb, nb);
    snapshot_place(&c->after, memory + (9 + SNAPSHOT_ARRAYS) * nb, nb);
    double *radius = memory + (9 + 2 * SNAPSHOT_ARRAYS) * nb, *b = radius + nb;
    s = read_positions(c);
    if (s == JANUS_STATUS_OK) s = gather(lammps, "radius", 1, radius, nb);
    if (s == JANUS_STATUS_OK) s = gather(lammps, "d_b", 1, b, nb);
    if (s == JANUS_STATUS_OK) {
        s = janus_simulation_create(params, options, nb, c->x, c->y, c->theta, b, radius,
                                    &c->sim);
        if (s != JANUS_STATUS_OK) s = janus_failed(s, "janus_simulation_create");
    }
    if (s != JANUS_STATUS_OK) {
        free(memory);
        free(c);
        return s;
    }
    *out = c;
    return JANUS_STATUS_OK;
}

janus_simulation *coupling_simulation(struct coupling *c) { return c ? c->sim : NULL; }

void coupling_free(struct coupling *c) {
    if (c == NULL) return;
    janus_simulation_free(c->sim);
    free(c->vec3);
    free(c);
}

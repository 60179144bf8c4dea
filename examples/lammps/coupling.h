/* coupling.h -- janus as a component of LAMMPS, through LAMMPS's C library
 * interface (library.h) and janus's C ABI (janus.h).
 *
 * Who does what
 * - LAMMPS owns the particles: its atom arrays hold the positions (x), the
 *   radii (atom_style sphere) and, as per-atom properties
 *   (fix property/atom d_theta d_b), the director angles and janus's boundary
 *   shifts b; its fixes and pair style add forces and torques of their own;
 *   its dumps and thermo output write the run.
 * - janus supplies what LAMMPS cannot: the hydrophobic forces and torques
 *   (screened-Laplace solve), the steric repulsion, and the mobility step
 *   (many-body Stokes solve, Adams–Bashforth 2), taking every force and
 *   torque LAMMPS computed as an external force
 *   (janus_simulation_set_external_forces).
 *
 * One coupling_step(c, dt):
 *   1. checks that LAMMPS still has janus's particles (count, IDs 1..n);
 *   2. gathers positions and directors from LAMMPS by atom ID (LAMMPS's are
 *      the truth: if a LAMMPS command moved atoms since the last step, janus
 *      takes them over, keeping its Adams–Bashforth history);
 *   3. `run 0 post no`: LAMMPS evaluates its forces f and torques at those
 *      positions (pair style + fixes; no integrator is defined, so nothing
 *      moves);
 *   4. hands them to janus as external forces and lets janus take the step;
 *   5. scatters the new positions and directors back into LAMMPS and runs
 *      `run 1 pre no post no` with LAMMPS's timestep set to dt: LAMMPS's
 *      clock follows janus's and its output (dumps every k steps) is
 *      written at the new positions.
 * A failed step returns a janus_status and leaves janus exactly as it was
 * (state, Adams–Bashforth history, external forces) and LAMMPS's atoms
 * untouched; coupling_error_message() says what went wrong.
 *
 * Units: LAMMPS `units nano` is janus's system with no conversion: nm, ns,
 * and force attogram nm/ns^2 = 1e-21 kg * 1e9 m/s^2 = 1e-12 N = 1 pN
 * (torque pN nm). coupling_create refuses any other unit style.
 *
 * What LAMMPS must be set up with (coupling_create checks each, by name):
 *   units nano, dimension 2, boundary f f p (janus's plane is unbounded: no
 *   periodic images in x or y), atom_style sphere, one MPI rank,
 *   fix ID all property/atom d_theta d_b, atom IDs 1..n, and no time
 *   integration fix (janus moves the atoms). The Debian build of LAMMPS has
 *   no C++ exceptions: a LAMMPS error ends the process, so the coupling
 *   checks what it can before handing LAMMPS anything (for example that
 *   janus's new positions are inside LAMMPS's box, which LAMMPS would
 *   otherwise report as lost atoms).
 */
#ifndef JANUS_LAMMPS_COUPLING_H
#define JANUS_LAMMPS_COUPLING_H

#include "janus.h"

struct coupling;

/* Creates janus's simulation from the atoms LAMMPS holds (x, radius,
 * d_theta, d_b, by atom ID) with `params` and `options`, coupled to the
 * LAMMPS instance `lammps` (from lammps_open_no_mpi; not owned: close it
 * after coupling_free). On success *out is the coupling. Errors:
 * NULL_POINTER, INVALID_PARAMETER (a LAMMPS setting above is missing),
 * NO_PARTICLES, NON_FINITE, OUT_OF_MEMORY, and those of janus_simulation_create. */
janus_status coupling_create(void *lammps, const janus_params *params,
                             const janus_options *options, struct coupling **out);

/* One coupled step of dt ns (see above). Errors: LENGTH_MISMATCH (LAMMPS's
 * atom count differs from janus's particle count), INVALID_PARAMETER (atom
 * IDs not 1..n; a particle janus would move outside LAMMPS's box),
 * NON_FINITE (a LAMMPS force, torque or position), and those of
 * janus_simulation_set_state, janus_simulation_set_external_forces and
 * janus_simulation_step. On error nothing has changed. */
janus_status coupling_step(struct coupling *c, double dt);

/* janus's simulation, for diagnostics and output (janus_simulation_get_state,
 * janus_simulation_diagnostics, ...). Owned by the coupling. */
janus_simulation *coupling_simulation(struct coupling *c);

/* What the last failed coupling call on this thread reported, NUL-terminated
 * ("" when none has failed). */
const char *coupling_error_message(void);

/* Frees the coupling and its janus simulation; LAMMPS is left open. NULL is
 * ignored. */
void coupling_free(struct coupling *c);

#endif /* JANUS_LAMMPS_COUPLING_H */

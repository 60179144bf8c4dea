! janus.f90 -- Fortran 2008 bindings of the janus C ABI (include/janus.h).
!
! Every function of janus.h has an explicit bind(c) interface here, and every
! struct a bind(c) derived type with the same fields in the same order; the
! test capi/tests/ffi.rs checks both against the header (function names and
! argument counts; every field's name, offset, size and kind against the C
! offsetof and sizeof). Documentation
! of each entry, units and array layouts: janus.h.
!
! Conventions: handles are type(c_ptr) (pass by value; create writes one);
! arrays are real(c_double) of the stated length (particle data: separate
! arrays of nb values); counts are integer(c_int64_t); every function returns
! an integer(c_int32_t) status, 0 = JANUS_STATUS_OK. Arguments the C side
! accepts as NULL are `optional` (an absent argument passes NULL).
!
! Structs: set struct_size before the first call that sees the struct,
! janus_*_default included (the library reads and writes exactly that many
! bytes):
!   options%struct_size = c_sizeof(options)
!   call check(janus_options_default(options))
!
! Build: gfortran -c janus.f90 (produces janus.mod); link with -ljanus.
module janus
  use, intrinsic :: iso_c_binding
  implicit none

  ! JANUS_ABI_VERSION of janus.h (Fortran names ignore case, so the constant
  ! cannot share the name of the function janus_abi_version).
  integer(c_int32_t), parameter :: JANUS_HEADER_ABI_VERSION = 3

  integer(c_int32_t), parameter :: JANUS_STATUS_OK = 0
  integer(c_int32_t), parameter :: JANUS_STATUS_NULL_POINTER = 1
  integer(c_int32_t), parameter :: JANUS_STATUS_BAD_STRUCT_SIZE = 2
  integer(c_int32_t), parameter :: JANUS_STATUS_PANIC = 3
  integer(c_int32_t), parameter :: JANUS_STATUS_BUFFER_TOO_SMALL = 4
  integer(c_int32_t), parameter :: JANUS_STATUS_BAD_POINT_COUNT = 5
  integer(c_int32_t), parameter :: JANUS_STATUS_NO_PARTICLES = 6
  integer(c_int32_t), parameter :: JANUS_STATUS_LENGTH_MISMATCH = 7
  integer(c_int32_t), parameter :: JANUS_STATUS_NON_FINITE = 8
  integer(c_int32_t), parameter :: JANUS_STATUS_NON_POSITIVE = 9
  integer(c_int32_t), parameter :: JANUS_STATUS_INVALID_PARAMETER = 10
  integer(c_int32_t), parameter :: JANUS_STATUS_OVERLAP = 11
  integer(c_int32_t), parameter :: JANUS_STATUS_NO_CONVERGENCE = 12
  integer(c_int32_t), parameter :: JANUS_STATUS_THREAD_POOL = 13
  integer(c_int32_t), parameter :: JANUS_STATUS_OUT_OF_MEMORY = 14
  integer(c_int32_t), parameter :: JANUS_STATUS_REENTRANT = 15
  integer(c_int32_t), parameter :: JANUS_STATUS_CALLBACK_FAILED = 16

  ! The most threads a handle's pool may have (janus_options%threads).
  integer(c_int64_t), parameter :: JANUS_MAX_THREADS = 256

  integer(c_int64_t), parameter :: JANUS_FLOW_NONE = 0
  integer(c_int64_t), parameter :: JANUS_FLOW_SHEAR = 1
  integer(c_int64_t), parameter :: JANUS_FLOW_TAYLOR_GREEN = 2
  integer(c_int64_t), parameter :: JANUS_FLOW_CALLBACK = 3

  integer(c_int64_t), parameter :: JANUS_LAYER_SINGLE = 0
  integer(c_int64_t), parameter :: JANUS_LAYER_DOUBLE = 1

  ! janus_options%interactions: how both solves sum the interactions.
  integer(c_int64_t), parameter :: JANUS_INTERACTIONS_AUTO = 0
  integer(c_int64_t), parameter :: JANUS_INTERACTIONS_DIRECT = 1
  integer(c_int64_t), parameter :: JANUS_INTERACTIONS_TREE = 2
  ! The particle count from which JANUS_INTERACTIONS_AUTO takes the tree
  ! (at gmres_tol >= JANUS_TREE_CROSSOVER_TOL; JANUS_TREE_CROSSOVER_TIGHT below).
  integer(c_int64_t), parameter :: JANUS_TREE_CROSSOVER = 100
  integer(c_int64_t), parameter :: JANUS_TREE_CROSSOVER_TIGHT = 400
  real(c_double), parameter :: JANUS_TREE_CROSSOVER_TOL = 1d-6

  type, bind(c) :: janus_gmres_params
    integer(c_size_t) :: struct_size
    real(c_double) :: tol
    integer(c_int64_t) :: restart
    integer(c_int64_t) :: max_iters
  end type

  type, bind(c) :: janus_gmres_info
    integer(c_size_t) :: struct_size
    integer(c_int64_t) :: iterations
    real(c_double) :: residual
  end type

  type, bind(c) :: janus_params
    integer(c_size_t) :: struct_size
    real(c_double) :: rho
    real(c_double) :: gamma
    real(c_double) :: repulsion_modulus
    real(c_double) :: repulsion_distance
    real(c_double) :: mu
    real(c_double) :: kbt
    real(c_double) :: contact_gap
  end type

  type, bind(c) :: janus_options
    integer(c_size_t) :: struct_size
    integer(c_int64_t) :: points
    real(c_double) :: gmres_tol
    integer(c_int64_t) :: gmres_restart
    integer(c_int64_t) :: gmres_max_iters
    integer(c_int64_t) :: hydrophobic
    integer(c_int64_t) :: repulsion
    integer(c_int64_t) :: hydrodynamics
    integer(c_int64_t) :: flow
    real(c_double) :: shear_rate
    real(c_double) :: taylor_green_amplitude
    real(c_double) :: taylor_green_length
    type(c_funptr) :: flow_callback
    type(c_ptr) :: flow_user
    integer(c_int64_t) :: threads
    real(c_double) :: series_tol
    real(c_double) :: tolerance
    real(c_double) :: design_gap
    integer(c_int64_t) :: thermal_seed
    integer(c_int64_t) :: interactions
    integer(c_int64_t) :: sqrt_max_products
    integer(c_int64_t) :: warm_start
  end type

  type, bind(c) :: janus_step_report
    integer(c_size_t) :: struct_size
    integer(c_int64_t) :: hydrophobic_iterations
    real(c_double) :: hydrophobic_residual
    integer(c_int64_t) :: mobility_iterations
    real(c_double) :: mobility_residual
    integer(c_int64_t) :: repulsion
    integer(c_int64_t) :: flow
    integer(c_int64_t) :: screened_laplace_evaluations
    integer(c_int64_t) :: stokes_evaluations
    integer(c_int64_t) :: flow_samples
    real(c_double) :: seconds_hydrophobic
    real(c_double) :: seconds_repulsion
    real(c_double) :: seconds_flow
    real(c_double) :: seconds_mobility
    real(c_double) :: seconds_advance
    integer(c_int64_t) :: rejected
  end type

  type, bind(c) :: janus_diagnostics
    integer(c_size_t) :: struct_size
    real(c_double) :: energy_hydrophobic
    real(c_double) :: energy_repulsion
    real(c_double) :: s2
    real(c_double) :: local_s2
    real(c_double) :: strain
    real(c_double) :: area_fraction
    real(c_double) :: center_x
    real(c_double) :: center_y
    real(c_double) :: closest_gap
    real(c_double) :: predicted_error
  end type

  ! The matrix-vector callback of janus_gmres_checked (the C typedef
  ! janus_matvec_status_fn): write y = A x and return 0, or return any other
  ! value to stop GMRES (JANUS_STATUS_CALLBACK_FAILED). Pass c_funloc of a
  ! procedure with this interface.
  abstract interface
    function janus_matvec_status_fn(n, x, y, user) bind(c)
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      integer(c_int64_t), value :: n
      real(c_double), intent(in) :: x(n)
      real(c_double), intent(out) :: y(n)
      type(c_ptr), value :: user
      integer(c_int32_t) :: janus_matvec_status_fn
    end function
  end interface

  interface
    function janus_version() bind(c, name="janus_version")
      import :: c_ptr
      type(c_ptr) :: janus_version
    end function

    function janus_abi_version() bind(c, name="janus_abi_version")
      import :: c_int32_t
      integer(c_int32_t) :: janus_abi_version
    end function

    function janus_screened_laplace_layer(layer, nb, x, y, theta, radius, rho, n, density, &
        m, tx, ty, out, grad_x, grad_y) bind(c, name="janus_screened_laplace_layer")
      import :: c_int32_t, c_int64_t, c_double
      integer(c_int64_t), value :: layer, nb, n, m
      real(c_double), intent(in) :: x(*), y(*), theta(*), radius(*), density(*), tx(*), ty(*)
      real(c_double), value :: rho
      real(c_double), intent(out) :: out(*)
      real(c_double), intent(out), optional :: grad_x(*), grad_y(*)
      integer(c_int32_t) :: janus_screened_laplace_layer
    end function

    function janus_stokes_double_layer(nb, x, y, theta, radius, n, eta_x, eta_y, m, tx, ty, &
        ux, uy) bind(c, name="janus_stokes_double_layer")
      import :: c_int32_t, c_int64_t, c_double
      integer(c_int64_t), value :: nb, n, m
      real(c_double), intent(in) :: x(*), y(*), theta(*), radius(*), eta_x(*), eta_y(*), tx(*), ty(*)
      real(c_double), intent(out) :: ux(*), uy(*)
      integer(c_int32_t) :: janus_stokes_double_layer
    end function

    function janus_stokes_single_layer(nb, x, y, theta, radius, n, mu, f_x, f_y, m, tx, ty, &
        ux, uy) bind(c, name="janus_stokes_single_layer")
      import :: c_int32_t, c_int64_t, c_double
      integer(c_int64_t), value :: nb, n, m
      real(c_double), value :: mu
      real(c_double), intent(in) :: x(*), y(*), theta(*), radius(*), f_x(*), f_y(*), tx(*), ty(*)
      real(c_double), intent(out) :: ux(*), uy(*)
      integer(c_int32_t) :: janus_stokes_single_layer
    end function

    function janus_gmres_workspace_size(n, restart, len) bind(c, name="janus_gmres_workspace_size")
      import :: c_int32_t, c_int64_t
      integer(c_int64_t), value :: n, restart
      integer(c_int64_t), intent(out) :: len
      integer(c_int32_t) :: janus_gmres_workspace_size
    end function

    ! matvec: c_funloc of a bind(c) subroutine (n, x, y, user) with
    ! integer(c_int64_t), value :: n; real(c_double) :: x(n), y(n); type(c_ptr), value :: user.
    function janus_gmres(n, matvec, user, b, x, params, work, work_len, info) &
        bind(c, name="janus_gmres")
      import :: c_int32_t, c_int64_t, c_double, c_funptr, c_ptr, janus_gmres_params, janus_gmres_info
      integer(c_int64_t), value :: n, work_len
      type(c_funptr), value :: matvec
      type(c_ptr), value :: user
      real(c_double), intent(in) :: b(*)
      real(c_double), intent(inout) :: x(*), work(*)
      type(janus_gmres_params), intent(in) :: params
      type(janus_gmres_info), intent(inout), optional :: info
      integer(c_int32_t) :: janus_gmres
    end function

    ! matvec: c_funloc of a bind(c) function with the interface
    ! janus_matvec_status_fn (below): 0 after writing y = A x, any other
    ! value stops GMRES with JANUS_STATUS_CALLBACK_FAILED, x unchanged.
    ! work: janus_gmres_workspace_size + n doubles.
    function janus_gmres_checked(n, matvec, user, b, x, params, work, work_len, info) &
        bind(c, name="janus_gmres_checked")
      import :: c_int32_t, c_int64_t, c_double, c_funptr, c_ptr, janus_gmres_params, janus_gmres_info
      integer(c_int64_t), value :: n, work_len
      type(c_funptr), value :: matvec
      type(c_ptr), value :: user
      real(c_double), intent(in) :: b(*)
      real(c_double), intent(inout) :: x(*), work(*)
      type(janus_gmres_params), intent(in) :: params
      type(janus_gmres_info), intent(inout), optional :: info
      integer(c_int32_t) :: janus_gmres_checked
    end function

    function janus_adams_bashforth2(n, y, f, f_prev, dt_prev, dt) bind(c, name="janus_adams_bashforth2")
      import :: c_int32_t, c_int64_t, c_double
      integer(c_int64_t), value :: n
      real(c_double), intent(inout) :: y(*)
      real(c_double), intent(in) :: f(*)
      real(c_double), intent(in), optional :: f_prev(*)
      real(c_double), value :: dt_prev, dt
      integer(c_int32_t) :: janus_adams_bashforth2
    end function

    function janus_simulation_create(params, options, nb, x, y, theta, b, radius, out) &
        bind(c, name="janus_simulation_create")
      import :: c_int32_t, c_int64_t, c_double, c_ptr, janus_params, janus_options
      type(janus_params), intent(in) :: params
      type(janus_options), intent(in) :: options
      integer(c_int64_t), value :: nb
      real(c_double), intent(in) :: x(*), y(*), theta(*), b(*), radius(*)
      type(c_ptr), intent(out) :: out
      integer(c_int32_t) :: janus_simulation_create
    end function

    function janus_simulation_workspace_size(params, options, nb, bytes) &
        bind(c, name="janus_simulation_workspace_size")
      import :: c_int32_t, c_int64_t, c_size_t, janus_params, janus_options
      type(janus_params), intent(in) :: params
      type(janus_options), intent(in) :: options
      integer(c_int64_t), value :: nb
      integer(c_size_t), intent(out) :: bytes
      integer(c_int32_t) :: janus_simulation_workspace_size
    end function

    function janus_simulation_workspace_size_for(params, options, nb, x, y, theta, b, radius, &
        bytes) bind(c, name="janus_simulation_workspace_size_for")
      import :: c_int32_t, c_int64_t, c_size_t, c_double, janus_params, janus_options
      type(janus_params), intent(in) :: params
      type(janus_options), intent(in) :: options
      integer(c_int64_t), value :: nb
      real(c_double), intent(in) :: x(*), y(*), theta(*), b(*), radius(*)
      integer(c_size_t), intent(out) :: bytes
      integer(c_int32_t) :: janus_simulation_workspace_size_for
    end function

    function janus_simulation_create_in(params, options, nb, x, y, theta, b, radius, memory, &
        bytes, out) bind(c, name="janus_simulation_create_in")
      import :: c_int32_t, c_int64_t, c_size_t, c_double, c_ptr, janus_params, janus_options
      type(janus_params), intent(in) :: params
      type(janus_options), intent(in) :: options
      integer(c_int64_t), value :: nb
      real(c_double), intent(in) :: x(*), y(*), theta(*), b(*), radius(*)
      type(c_ptr), value :: memory
      integer(c_size_t), value :: bytes
      type(c_ptr), intent(out) :: out
      integer(c_int32_t) :: janus_simulation_create_in
    end function

    subroutine janus_simulation_free(simulation) bind(c, name="janus_simulation_free")
      import :: c_ptr
      type(c_ptr), value :: simulation
    end subroutine

    function janus_simulation_len(simulation, nb) bind(c, name="janus_simulation_len")
      import :: c_int32_t, c_int64_t, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), intent(out) :: nb
      integer(c_int32_t) :: janus_simulation_len
    end function

    function janus_simulation_resolution(simulation, points, gmres_tol, series_tol) &
        bind(c, name="janus_simulation_resolution")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), intent(out) :: points
      real(c_double), intent(out) :: gmres_tol, series_tol
      integer(c_int32_t) :: janus_simulation_resolution
    end function

    function janus_simulation_refine(simulation, points) bind(c, name="janus_simulation_refine")
      import :: c_int32_t, c_int64_t, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), intent(out) :: points
      integer(c_int32_t) :: janus_simulation_refine
    end function

    function janus_simulation_adapt(simulation, points) bind(c, name="janus_simulation_adapt")
      import :: c_int32_t, c_int64_t, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), intent(out) :: points
      integer(c_int32_t) :: janus_simulation_adapt
    end function

    function janus_simulation_step(simulation, dt, report) bind(c, name="janus_simulation_step")
      import :: c_int32_t, c_double, c_ptr, janus_step_report
      type(c_ptr), value :: simulation
      real(c_double), value :: dt
      type(janus_step_report), intent(inout), optional :: report
      integer(c_int32_t) :: janus_simulation_step
    end function

    function janus_simulation_get_state(simulation, time, steps, x, y, theta, has_previous, &
        previous_dt, previous_vx, previous_vy, previous_omega) bind(c, name="janus_simulation_get_state")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: time, previous_dt
      integer(c_int64_t), intent(out) :: steps, has_previous
      real(c_double), intent(out) :: x(*), y(*), theta(*), previous_vx(*), previous_vy(*), previous_omega(*)
      integer(c_int32_t) :: janus_simulation_get_state
    end function

    function janus_simulation_set_state(simulation, time, steps, x, y, theta, has_previous, &
        previous_dt, previous_vx, previous_vy, previous_omega) bind(c, name="janus_simulation_set_state")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), value :: time, previous_dt
      integer(c_int64_t), value :: steps, has_previous
      real(c_double), intent(in) :: x(*), y(*), theta(*)
      real(c_double), intent(in), optional :: previous_vx(*), previous_vy(*), previous_omega(*)
      integer(c_int32_t) :: janus_simulation_set_state
    end function

    function janus_simulation_get_solver_guess(simulation, hydrophobic, hydrophobic_len, has_hydrophobic, &
        mobility, mobility_len, has_mobility) bind(c, name="janus_simulation_get_solver_guess")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out), optional :: hydrophobic(*), mobility(*)
      integer(c_int64_t), value :: hydrophobic_len, mobility_len
      integer(c_int64_t), intent(out) :: has_hydrophobic, has_mobility
      integer(c_int32_t) :: janus_simulation_get_solver_guess
    end function

    function janus_simulation_set_solver_guess(simulation, has_hydrophobic, hydrophobic, hydrophobic_len, &
        has_mobility, mobility, mobility_len) bind(c, name="janus_simulation_set_solver_guess")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), value :: has_hydrophobic, has_mobility, hydrophobic_len, mobility_len
      real(c_double), intent(in), optional :: hydrophobic(*), mobility(*)
      integer(c_int32_t) :: janus_simulation_set_solver_guess
    end function

    function janus_simulation_dynamics(simulation, fx, fy, torque, vx, vy, omega, &
        energy_hydrophobic, energy_repulsion) bind(c, name="janus_simulation_dynamics")
      import :: c_int32_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: fx(*), fy(*), torque(*), vx(*), vy(*), omega(*)
      real(c_double), intent(out) :: energy_hydrophobic, energy_repulsion
      integer(c_int32_t) :: janus_simulation_dynamics
    end function

    function janus_simulation_diagnostics(simulation, diagnostics) bind(c, name="janus_simulation_diagnostics")
      import :: c_int32_t, c_ptr, janus_diagnostics
      type(c_ptr), value :: simulation
      type(janus_diagnostics), intent(inout) :: diagnostics
      integer(c_int32_t) :: janus_simulation_diagnostics
    end function

    function janus_simulation_set_reference(simulation) bind(c, name="janus_simulation_set_reference")
      import :: c_int32_t, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int32_t) :: janus_simulation_set_reference
    end function

    function janus_simulation_order_parameter(simulation, m, tx, ty, u) &
        bind(c, name="janus_simulation_order_parameter")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), value :: m
      real(c_double), intent(in) :: tx(*), ty(*)
      real(c_double), intent(out) :: u(*)
      integer(c_int32_t) :: janus_simulation_order_parameter
    end function

    function janus_simulation_fluid_velocity(simulation, m, tx, ty, ux, uy) &
        bind(c, name="janus_simulation_fluid_velocity")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), value :: m
      real(c_double), intent(in) :: tx(*), ty(*)
      real(c_double), intent(out) :: ux(*), uy(*)
      integer(c_int32_t) :: janus_simulation_fluid_velocity
    end function

    function janus_simulation_order_parameter_gradient(simulation, m, tx, ty, u, gx, gy) &
        bind(c, name="janus_simulation_order_parameter_gradient")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), value :: m
      real(c_double), intent(in) :: tx(*), ty(*)
      real(c_double), intent(out) :: u(*), gx(*), gy(*)
      integer(c_int32_t) :: janus_simulation_order_parameter_gradient
    end function

    function janus_simulation_fluid_velocity_gradient(simulation, m, tx, ty, ux, uy, &
        dudx, dudy, dvdx, dvdy) bind(c, name="janus_simulation_fluid_velocity_gradient")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      integer(c_int64_t), value :: m
      real(c_double), intent(in) :: tx(*), ty(*)
      real(c_double), intent(out) :: ux(*), uy(*), dudx(*), dudy(*), dvdx(*), dvdy(*)
      integer(c_int32_t) :: janus_simulation_fluid_velocity_gradient
    end function

    ! dudn: nb*n values, node k of particle i at i*n + k (n from janus_simulation_resolution)
    function janus_simulation_boundary_normal_derivative(simulation, dudn) &
        bind(c, name="janus_simulation_boundary_normal_derivative")
      import :: c_int32_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: dudn(*)
      integer(c_int32_t) :: janus_simulation_boundary_normal_derivative
    end function

    ! each output optional (absent = NULL, not wanted); nb*n values each
    function janus_simulation_densities(simulation, sigma, yx, yy) &
        bind(c, name="janus_simulation_densities")
      import :: c_int32_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out), optional :: sigma(*), yx(*), yy(*)
      integer(c_int32_t) :: janus_simulation_densities
    end function

    function janus_simulation_local_order(simulation, s2, neighbours) &
        bind(c, name="janus_simulation_local_order")
      import :: c_int32_t, c_int64_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: s2(*)
      integer(c_int64_t), intent(out) :: neighbours(*)
      integer(c_int32_t) :: janus_simulation_local_order
    end function

    function janus_simulation_set_external_forces(simulation, fx, fy, torque) &
        bind(c, name="janus_simulation_set_external_forces")
      import :: c_int32_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(in) :: fx(*), fy(*), torque(*)
      integer(c_int32_t) :: janus_simulation_set_external_forces
    end function

    function janus_simulation_get_external_forces(simulation, fx, fy, torque) &
        bind(c, name="janus_simulation_get_external_forces")
      import :: c_int32_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: fx(*), fy(*), torque(*)
      integer(c_int32_t) :: janus_simulation_get_external_forces
    end function

    function janus_simulation_hydrophobic_forces(simulation, fx, fy, torque, energy, info) &
        bind(c, name="janus_simulation_hydrophobic_forces")
      import :: c_int32_t, c_double, c_ptr, janus_gmres_info
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: fx(*), fy(*), torque(*), energy
      type(janus_gmres_info), intent(inout), optional :: info
      integer(c_int32_t) :: janus_simulation_hydrophobic_forces
    end function

    function janus_simulation_repulsion_forces(simulation, fx, fy, torque, energy) &
        bind(c, name="janus_simulation_repulsion_forces")
      import :: c_int32_t, c_double, c_ptr
      type(c_ptr), value :: simulation
      real(c_double), intent(out) :: fx(*), fy(*), torque(*), energy
      integer(c_int32_t) :: janus_simulation_repulsion_forces
    end function

    function janus_simulation_mobility(simulation, fx, fy, torque, vx, vy, omega, info) &
        bind(c, name="janus_simulation_mobility")
      import :: c_int32_t, c_double, c_ptr, janus_gmres_info
      type(c_ptr), value :: simulation
      real(c_double), intent(in) :: fx(*), fy(*), torque(*)
      real(c_double), intent(out) :: vx(*), vy(*), omega(*)
      type(janus_gmres_info), intent(inout), optional :: info
      integer(c_int32_t) :: janus_simulation_mobility
    end function

    function janus_status_message(status) bind(c, name="janus_status_message")
      import :: c_int32_t, c_ptr
      integer(c_int32_t), value :: status
      type(c_ptr) :: janus_status_message
    end function

    function janus_last_error_message(buf, len) bind(c, name="janus_last_error_message")
      import :: c_size_t, c_char
      character(kind=c_char), intent(out) :: buf(*)
      integer(c_size_t), value :: len
      integer(c_size_t) :: janus_last_error_message
    end function

    function janus_params_default(params) bind(c, name="janus_params_default")
      import :: c_int32_t, janus_params
      type(janus_params), intent(inout) :: params
      integer(c_int32_t) :: janus_params_default
    end function

    function janus_options_default(options) bind(c, name="janus_options_default")
      import :: c_int32_t, janus_options
      type(janus_options), intent(inout) :: options
      integer(c_int32_t) :: janus_options_default
    end function

    function janus_gmres_params_default(params) bind(c, name="janus_gmres_params_default")
      import :: c_int32_t, janus_gmres_params
      type(janus_gmres_params), intent(inout) :: params
      integer(c_int32_t) :: janus_gmres_params_default
    end function

    function janus_gmres_info_default(info) bind(c, name="janus_gmres_info_default")
      import :: c_int32_t, janus_gmres_info
      type(janus_gmres_info), intent(inout) :: info
      integer(c_int32_t) :: janus_gmres_info_default
    end function

    function janus_step_report_default(report) bind(c, name="janus_step_report_default")
      import :: c_int32_t, janus_step_report
      type(janus_step_report), intent(inout) :: report
      integer(c_int32_t) :: janus_step_report_default
    end function

    function janus_diagnostics_default(diagnostics) bind(c, name="janus_diagnostics_default")
      import :: c_int32_t, janus_diagnostics
      type(janus_diagnostics), intent(inout) :: diagnostics
      integer(c_int32_t) :: janus_diagnostics_default
    end function
  end interface

contains

  ! A static C string (janus_version, janus_status_message) as a Fortran string.
  function janus_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: k, n
    interface
      function c_strlen(str) bind(c, name="strlen")
        import :: c_ptr, c_size_t
        type(c_ptr), value :: str
        integer(c_size_t) :: c_strlen
      end function
    end interface
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: s)
    do k = 1, n
      s(k:k) = chars(k)
    end do
  end function
end module janus

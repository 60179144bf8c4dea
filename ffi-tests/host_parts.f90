! The step's parts through the Fortran module janus: the reference scene of
! scene.c with the external forces of host_parts.c; prints the forces
! (hydrophobic + repulsion) + external and the velocities the mobility entry
! gives for them, then those of one step, each as 17 significant digits;
! capi/tests/ffi.rs compares them with the Rust API's dynamics, bit for bit.
! Also calls each field entry once (optional outputs absent: NULL).
program host_parts
  use, intrinsic :: iso_c_binding
  use janus
  implicit none
  integer(c_int64_t), parameter :: nb = 3
  real(c_double) :: x(nb) = [0.0d0, 3.0d0, 1.4d0], y(nb) = [0.0d0, 0.2d0, 2.6d0]
  real(c_double) :: theta(nb) = [0.3d0, 2.0d0, -1.2d0], b(nb) = [0.0d0, 0.2d0, -0.1d0]
  real(c_double) :: radius(nb) = 1.25d0
  real(c_double) :: ext_fx(nb) = [0.4d0, -1.1d0, 0.25d0], ext_fy(nb) = [-0.7d0, 0.3d0, 0.9d0]
  real(c_double) :: ext_t(nb) = [0.2d0, 0.6d0, -0.5d0]
  type(janus_params) :: params
  type(janus_options) :: options
  type(c_ptr) :: sim
  real(c_double), allocatable :: sigma(:)
  real(c_double) :: s2(nb), tx(1) = [5.0d0], ty(1) = [4.0d0], g(6), gtol, stol
  integer(c_int64_t) :: near(nb), n

  params%struct_size = c_sizeof(params)
  call check(janus_params_default(params), "params_default")
  options%struct_size = c_sizeof(options)
  call check(janus_options_default(options), "options_default")
  options%flow = JANUS_FLOW_SHEAR
  options%shear_rate = 0.05d0
  call check(janus_simulation_create(params, options, nb, x, y, theta, b, radius, sim), "create")
  call check(janus_simulation_set_external_forces(sim, ext_fx, ext_fy, ext_t), "set_external_forces")
  call show(sim)
  call check(janus_simulation_step(sim, 0.01d0), "step")
  call show(sim)
  call check(janus_simulation_resolution(sim, n, gtol, stol), "resolution")
  allocate (sigma(nb * n))
  call check(janus_simulation_boundary_normal_derivative(sim, sigma), "boundary_normal_derivative")
  call check(janus_simulation_densities(sim, sigma=sigma), "densities")
  call check(janus_simulation_order_parameter_gradient(sim, 1_c_int64_t, tx, ty, g(1:), g(2:), &
      g(3:)), "order_parameter_gradient")
  call check(janus_simulation_fluid_velocity_gradient(sim, 1_c_int64_t, tx, ty, g(1:), g(2:), &
      g(3:), g(4:), g(5:), g(6:)), "fluid_velocity_gradient")
  call check(janus_simulation_local_order(sim, s2, near), "local_order")
  if (any(near /= nb - 1)) stop 1
  call janus_simulation_free(sim)

contains

  subroutine check(status, what)
    integer(c_int32_t), intent(in) :: status
    character(len=*), intent(in) :: what
    if (status /= JANUS_STATUS_OK) then
      write (0, '(a, ": ", a)') what, janus_string(janus_status_message(status))
      stop 1
    end if
  end subroutine

  subroutine show(sim)
    type(c_ptr), intent(in) :: sim
    real(c_double) :: h(3 * nb), r(3 * nb), f(3 * nb), v(3 * nb), eh, er
    type(janus_gmres_info) :: info
    integer :: k
    info%struct_size = c_sizeof(info)
    call check(janus_gmres_info_default(info), "gmres_info_default")
    call check(janus_simulation_hydrophobic_forces(sim, h(1:), h(nb + 1:), h(2 * nb + 1:), eh, &
        info), "hydrophobic_forces")
    if (info%iterations <= 0) stop 1
    call check(janus_simulation_repulsion_forces(sim, r(1:), r(nb + 1:), r(2 * nb + 1:), er), &
        "repulsion_forces")
    f(1:nb) = (h(1:nb) + r(1:nb)) + ext_fx
    f(nb + 1:2 * nb) = (h(nb + 1:2 * nb) + r(nb + 1:2 * nb)) + ext_fy
    f(2 * nb + 1:) = h(2 * nb + 1:) + ext_t
    call check(janus_simulation_mobility(sim, f(1:), f(nb + 1:), f(2 * nb + 1:), v(1:), &
        v(nb + 1:), v(2 * nb + 1:)), "mobility")
    do k = 1, size(f)
      write (*, '(es25.17e3)') f(k)
    end do
    do k = 1, size(v)
      write (*, '(es25.17e3)') v(k)
    end do
  end subroutine
end program host_parts

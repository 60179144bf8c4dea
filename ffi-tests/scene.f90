! The reference scene of scene.c through the Fortran module janus: the same
! values in the same order, each as 17 significant digits.
!
! usage: scene_f90 THREADS [KBT SEED]   (KBT SEED: thermal noise, as scene.c)
program scene
  use, intrinsic :: iso_c_binding
  use janus
  implicit none
  integer(c_int64_t), parameter :: nb = 3
  real(c_double) :: x(nb) = [0.0d0, 3.0d0, 1.4d0], y(nb) = [0.0d0, 0.2d0, 2.6d0]
  real(c_double) :: theta(nb) = [0.3d0, 2.0d0, -1.2d0], b(nb) = [0.0d0, 0.2d0, -0.1d0]
  real(c_double) :: radius(nb) = 1.25d0
  type(janus_params) :: params
  type(janus_options) :: options
  type(janus_step_report) :: report
  type(c_ptr) :: sim
  character(len=16) :: arg
  integer :: k, threads

  call get_command_argument(1, arg)
  read (arg, *) threads
  params%struct_size = c_sizeof(params)
  call check(janus_params_default(params), "params_default")
  options%struct_size = c_sizeof(options)
  call check(janus_options_default(options), "options_default")
  options%threads = threads
  options%flow = JANUS_FLOW_SHEAR
  options%shear_rate = 0.05d0
  if (command_argument_count() == 3) then
    call get_command_argument(2, arg)
    read (arg, *) params%kbt
    call get_command_argument(3, arg)
    read (arg, *) options%thermal_seed
  end if
  call refused(99_c_int64_t, 100_c_int64_t, "options.interactions")
  call refused(JANUS_INTERACTIONS_AUTO, 0_c_int64_t, "sqrt_max_products")
  call check(janus_simulation_create(params, options, nb, x, y, theta, b, radius, sim), "create")
  report%struct_size = c_sizeof(report)
  call check(janus_step_report_default(report), "step_report_default")
  call show(sim)
  do k = 1, 4
    call check(janus_simulation_step(sim, 0.01d0, report), "step")
    call show(sim)
  end do
  call janus_simulation_free(sim)

contains

  ! A bad janus_options%interactions or %sqrt_max_products is refused at
  ! creation as INVALID_PARAMETER, the detail naming the option.
  subroutine refused(interactions, sqrt_max_products, name)
    integer(c_int64_t), intent(in) :: interactions, sqrt_max_products
    character(len=*), intent(in) :: name
    type(janus_options) :: bad
    type(c_ptr) :: none
    character(kind=c_char) :: detail(256)
    character(len=256) :: text
    integer(c_size_t) :: n
    integer :: k
    bad = options
    bad%interactions = interactions
    bad%sqrt_max_products = sqrt_max_products
    if (janus_simulation_create(params, bad, nb, x, y, theta, b, radius, none) &
        /= JANUS_STATUS_INVALID_PARAMETER) then
      write (0, '(a, a)') "not refused: ", name
      stop 1
    end if
    n = janus_last_error_message(detail, size(detail, kind=c_size_t))
    text = ""
    do k = 1, int(min(n, 255_c_size_t))
      text(k:k) = detail(k)
    end do
    if (index(text, name) == 0) then
      write (0, '(a, a, a, a)') "detail of ", name, ": ", trim(text)
      stop 1
    end if
  end subroutine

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
    real(c_double) :: d(6 * nb), e(2), s(3 * nb), prev(3 * nb), time, pdt
    integer(c_int64_t) :: steps, has
    integer :: k
    call check(janus_simulation_dynamics(sim, d(1:), d(nb + 1:), d(2 * nb + 1:), d(3 * nb + 1:), &
        d(4 * nb + 1:), d(5 * nb + 1:), e(1), e(2)), "dynamics")
    call check(janus_simulation_get_state(sim, time, steps, s(1:), s(nb + 1:), s(2 * nb + 1:), &
        has, pdt, prev(1:), prev(nb + 1:), prev(2 * nb + 1:)), "get_state")
    do k = 1, size(d)
      write (*, '(es25.17e3)') d(k)
    end do
    write (*, '(es25.17e3)') e
    do k = 1, size(s)
      write (*, '(es25.17e3)') s(k)
    end do
  end subroutine
end program scene

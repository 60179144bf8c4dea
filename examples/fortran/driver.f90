! A Fortran driver: GMRES with a Fortran matrix-vector callback and a
! workspace from the size query, one Adams-Bashforth step, and a small
! simulation with a Fortran background-flow callback.
!
!   gfortran -c PREFIX/include/janus.f90
!   gfortran examples/fortran/driver.f90 janus.o PREFIX/lib/libjanus.a -lpthread -ldl -lm
program driver
  use, intrinsic :: iso_c_binding
  use janus
  implicit none
  integer(c_int64_t), parameter :: n = 6, nb = 2
  real(c_double), target :: rate = 0.02d0
  real(c_double) :: b(n), x(n), y(3), f(3)
  real(c_double), allocatable :: work(:)
  integer(c_int64_t) :: len, k
  type(janus_gmres_params) :: gp
  type(janus_gmres_info) :: info
  type(janus_params) :: params
  type(janus_options) :: options
  type(c_ptr) :: sim
  real(c_double) :: px(nb) = [0d0, 3d0], py(nb) = [0d0, 0d0], th(nb) = [0d0, 3.14159d0]
  real(c_double) :: shift(nb) = 0d0, radius(nb) = 1.25d0
  real(c_double) :: fx(nb), fy(nb), tq(nb), vx(nb), vy(nb), om(nb), eh, er

  write (*, '(a, a)') 'janus ', janus_string(janus_version())
  ! GMRES on the tridiagonal (-1, 4, -1) matrix.
  b = [(real(k, c_double), k = 1, n)]
  x = 0d0
  gp%struct_size = c_sizeof(gp)
  call check(janus_gmres_params_default(gp), 'gmres_params')
  info%struct_size = c_sizeof(info)
  call check(janus_gmres_info_default(info), 'gmres_info')
  call check(janus_gmres_workspace_size(n, gp%restart, len), 'gmres_workspace_size')
  allocate (work(len))
  call check(janus_gmres(n, c_funloc(tridiagonal), c_null_ptr, b, x, gp, work, len, info), 'gmres')
  write (*, '(a, i0, a, es10.2)') 'GMRES solved in ', info%iterations, ' iterations, residual ', &
      info%residual

  ! One forward Euler step (no previous rates: f_prev absent).
  y = 1d0
  f = [1d0, 2d0, 3d0]
  call check(janus_adams_bashforth2(3_c_int64_t, y, f, dt_prev=0d0, dt=0.1d0), 'adams_bashforth2')
  write (*, '(a, 3f6.2)') 'Euler step: ', y

  ! Two particles in a shear flow given by a Fortran callback.
  params%struct_size = c_sizeof(params)
  call check(janus_params_default(params), 'params')
  options%struct_size = c_sizeof(options)
  call check(janus_options_default(options), 'options')
  options%flow = JANUS_FLOW_CALLBACK
  options%flow_callback = c_funloc(shear)
  options%flow_user = c_loc(rate)
  call check(janus_simulation_create(params, options, nb, px, py, th, shift, radius, sim), 'create')
  do k = 1, 5
    call check(janus_simulation_step(sim, 0.01d0), 'step')
  end do
  call check(janus_simulation_dynamics(sim, fx, fy, tq, vx, vy, om, eh, er), 'dynamics')
  write (*, '(a, 2es14.5)') 'velocities of particle 1: ', vx(1), vy(1)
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

  subroutine tridiagonal(m, v, w, user) bind(c)
    integer(c_int64_t), value :: m
    real(c_double), intent(in) :: v(m)
    real(c_double), intent(out) :: w(m)
    type(c_ptr), value :: user
    integer(c_int64_t) :: i
    do i = 1, m
      w(i) = 4d0 * v(i)
      if (i > 1) w(i) = w(i) - v(i - 1)
      if (i < m) w(i) = w(i) - v(i + 1)
    end do
  end subroutine

  subroutine shear(px, py, u, v, user) bind(c)
    real(c_double), value :: px, py
    real(c_double), intent(out) :: u, v
    type(c_ptr), value :: user
    real(c_double), pointer :: gdot
    call c_f_pointer(user, gdot)
    u = gdot * py
    v = 0d0 + 0d0 * px
  end subroutine
end program driver

! c_sizeof of every derived type of janus.f90, as sizes.c prints sizeof.
program sizes
  use, intrinsic :: iso_c_binding
  use janus
  implicit none
  type(janus_gmres_params) :: gp
  type(janus_gmres_info) :: gi
  type(janus_params) :: p
  type(janus_options) :: o
  type(janus_step_report) :: r
  type(janus_diagnostics) :: d
  write (*, '(a, 1x, i0)') "janus_gmres_params", c_sizeof(gp)
  write (*, '(a, 1x, i0)') "janus_gmres_info", c_sizeof(gi)
  write (*, '(a, 1x, i0)') "janus_params", c_sizeof(p)
  write (*, '(a, 1x, i0)') "janus_options", c_sizeof(o)
  write (*, '(a, 1x, i0)') "janus_step_report", c_sizeof(r)
  write (*, '(a, 1x, i0)') "janus_diagnostics", c_sizeof(d)
end program sizes

//! Special functions the kernels need, written for `no_std`.

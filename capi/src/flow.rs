//! A background flow supplied by a C callback.

use core::ffi::c_void;

use kernel::buffer::Footprint;
use kernel::flow::{Flow, VelocityField};

use crate::arena::try_box;
use crate::status::{fail, janus_status};
use crate::structs::{janus_flow, janus_options};

/// The caller's function and its user pointer.
struct Callback {
    f: unsafe extern "C" fn(f64, f64, *mut f64, *mut f64, *mut c_void),
    user: *mut c_void,
}

// SAFETY: the header's contract for `flow_callback`: it may be called from
// the handle's worker thread (one call at a time, never concurrently for one
// handle), and `flow_user` stays valid and usable from that thread while the
// handle lives.
unsafe impl Send for Callback {}

impl VelocityField for Callback {
    fn velocity(&mut self, x: f64, y: f64) -> [f64; 2] {
        let (mut u, mut v) = (0.0, 0.0);
        // SAFETY: the caller supplied a function of this signature; it writes
        // the two doubles and returns normally (header contract).
        unsafe { (self.f)(x, y, &mut u, &mut v, self.user) };
        [u, v]
    }
}

/// The memory of the flow of the options beyond the kernel's: the callback
/// box, for `JANUS_FLOW_CALLBACK`.
pub(crate) fn flow_footprint(o: &janus_options) -> Option<Footprint> {
    match o.flow == janus_flow::Callback as i64 {
        true => Footprint::of::<Callback>(1),
        false => Some(Footprint::default()),
    }
}

/// The kernel's flow for the options' `flow` fields.
pub(crate) fn flow_of(o: &janus_options) -> Result<Flow, janus_status> {
    let kind = [
        janus_flow::None,
        janus_flow::Shear,
        janus_flow::TaylorGreen,
        janus_flow::Callback,
    ]
    .into_iter()
    .find(|k| *k as i64 == o.flow);
    match kind {
        Some(janus_flow::None) => Ok(Flow::None),
        Some(janus_flow::Shear) => Ok(Flow::Shear { rate: o.shear_rate }),
        Some(janus_flow::TaylorGreen) => Ok(Flow::TaylorGreen {
            amplitude: o.taylor_green_amplitude,
            length: o.taylor_green_length,
        }),
        Some(janus_flow::Callback) => match o.flow_callback {
            Some(f) => Ok(Flow::Custom(try_box(Callback {
                f,
                user: o.flow_user,
            })?)),
            None => Err(fail(
                janus_status::NullPointer,
                format_args!("options.flow_callback is NULL with JANUS_FLOW_CALLBACK"),
            )),
        },
        None => Err(fail(
            janus_status::InvalidParameter,
            format_args!("options.flow = {} is not a janus_flow value", o.flow),
        )),
    }
}

//! The Stokes mobility problem of rigid disks in a viscous solvent.

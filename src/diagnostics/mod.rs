//! Diagnostics of a configuration: order parameters, strain, areas.

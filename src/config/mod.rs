//! Initial configurations: random boxes, vesicles, lattices.

//! The sixdof crate's integration tests, in one binary: one module per
//! subject, the Table I vehicle they share in `common`, and the binary's
//! counting allocator in `allocations`.

mod allocations;
mod analytic;
mod bad_input;
mod common;
mod deck;
mod extreme_input;
mod integrator;
mod mach_table;
mod no_allocation;
mod rk4_memory;
mod simulator;

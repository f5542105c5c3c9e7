//! The tricyclic crate's integration tests, one binary: the property tests
//! of the exact solution and Vaughn's approximations, the exact solution
//! against its equation, and the report's Table I example.

mod approximations;
mod exact_solution;
mod linear_deck;
mod point_mass;
mod vaughn1968_table1;

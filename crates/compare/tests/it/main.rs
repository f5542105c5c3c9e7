//! The integration tests of `compare`: one test binary, one module per
//! subject (the command line, case files, the models' agreement, sweeps, the
//! fuzzers, the layers), so that they build and link once.

mod alpha_table;
mod case_files;
mod cli_run;
mod cli_sixdof;
mod cli_sweep;
mod cli_sweep_checks;
mod cli_theory;
mod commands_in_process;
mod common;
mod common_fuzz;
mod deck;
mod extended_theory;
mod figures_readable;
mod fit;
mod fit_cli;
mod fit_fuzz;
mod fuzz;
mod hostile_files;
mod hostile_inputs;
mod html_pages;
mod identify_cli;
mod identify_coverage;
mod identify_decks;
mod identify_forms;
mod identify_fuzz;
mod identify_spec;
mod layers;
mod limit_cycle;
mod markdown_renders;
mod non_rolling;
mod quasi_linear;
mod quasi_linear_deck;
mod readme_formats;
mod reference_cli;
mod reliability;
mod results_fresh;
mod small_angle;
mod step_sequence;
mod summary_read_back;

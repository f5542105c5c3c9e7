//! The report layer: what the tool computes from a validated case and how
//! it is written. Nothing here reads a case file that the case layer has
//! not validated and built; nothing in the case layer depends on this one.
//!
//! | module | does |
//! |---|---|
//! | `cells` | the one way every output writes a number that may be undefined |
//! | `amplitude` | the amplitude plane's equilibria and verdict, and the stability at the amplitude flown |
//! | [`theory`] | the closed-form solution of a case as a table, JSON and CSV |
//! | [`sixdof`] | the 6-DOF run of a case as a table, JSON and CSV |
//! | [`metrics`] | the error of the theory against its truth |
//! | `windows` | the truth's modes along the flight by windowed fits, and each theory's frequency error |
//! | [`truth`] | what the theory is compared with: the 6-DOF's run or an external history |
//! | `budget` | each step of the extended theory against the truth |
//! | [`fit`] | the motion fitted to an angle history and the coefficients it implies (JSON, CSV; the text table in `fit/table.rs`) |
//! | `foreign` | reading back the model crates' types that `summary.json` holds |
//! | [`comparison`] | the theory against one truth, every history evaluated once |
//! | [`summary`] | `summary.json` of a comparison, and the table `run` prints |
//! | `history_csv` | `history.csv` of a comparison |
//! | `columns` | the typed column groups of summary.csv and points.csv |
//! | [`batch`] | the batch report `summary.csv`, `summary.md` and the README table |
//! | `check` | verdicts against a case's `[check]` limits: the regression check |
//! | `verdict` | whether the theory holds at the agreement the report claims, and which idealisation is responsible where not |
//! | `range` | a range history's angles in the theory's form and back: the body axis's pitch and yaw against the path's own turn |

pub(crate) mod amplitude;
pub mod batch;
pub(crate) mod budget;
pub(crate) mod cells;
pub(crate) mod check;
pub(crate) mod columns;
pub mod comparison;
pub mod fit;
pub(crate) mod foreign;
pub(crate) mod history_csv;
pub mod metrics;
pub(crate) mod range;
pub mod sixdof;
pub mod summary;
pub mod theory;
pub mod truth;
pub(crate) mod verdict;
pub(crate) mod windows;

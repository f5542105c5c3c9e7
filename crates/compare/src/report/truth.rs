//! What the theory is compared with (docs/model.md §16): the 6-DOF's run
//! of the case on its grid, or an external angle history (another
//! simulation, flight data, a published table; `run --reference`,
//! `check --reference`).
//!
//! Either gives the times compared and xi at each: the 6-DOF's xi_6 in
//! total-angle form at every grid point; a reference's xi = beta + i alpha
//! at its points that have both angles (a point with one angle is left out
//! of the metrics, which need both, but is fitted). The extended theory
//! steps on a uniform grid from t = 0: the 6-DOF's own, or the one that
//! holds every time of the reference (gaps allowed); a reference whose
//! times lie on none has no extended theory.

use case::history::History;
use num_complex::Complex64;
use sixdof::Run;
use tricyclic::TimeGrid;
use tricyclic::fit::Observation;

/// What the theory is compared with.
#[derive(Debug, Clone)]
pub(crate) enum Truth {
    /// The 6-DOF's run on the comparison grid.
    Sixdof(Run),
    /// An external history.
    Reference(Reference),
}

/// An external history and its complete points.
#[derive(Debug, Clone)]
pub(crate) struct Reference {
    /// The history as read.
    pub(crate) history: History,
    /// The times of the points with both angles.
    pub(crate) times: Vec<f64>,
    /// xi at those times (rad).
    pub(crate) xi: Vec<Complex64>,
}

impl Reference {
    /// The complete points of `history` (an error naming its file when it
    /// has none).
    pub(crate) fn new(history: History) -> Result<Self, case::history::HistoryError> {
        let (times, xi) = history.complete_points()?;
        Ok(Self { history, times, xi })
    }

    /// Points read with one angle only, left out of the metrics.
    pub(crate) fn skipped(&self) -> usize {
        self.history.observations.len() - self.times.len()
    }
}

impl Truth {
    /// The name of the history in files and messages: `6-DOF`, or the
    /// reference's file.
    pub(crate) fn name(&self) -> String {
        match self {
            Truth::Sixdof(_) => "6-DOF".to_owned(),
            Truth::Reference(r) => r.history.path.display().to_string(),
        }
    }

    /// The observations a fit of the truth reads: both angles of xi_6 at
    /// each 6-DOF sample; every point of a reference, partial ones too.
    pub(crate) fn observations(&self) -> Vec<Observation> {
        match self {
            Truth::Sixdof(run) => sixdof_observations(run),
            Truth::Reference(r) => r.history.observations.clone(),
        }
    }

    /// The 6-DOF's run, if the truth is one.
    pub(crate) fn run(&self) -> Option<&Run> {
        match self {
            Truth::Sixdof(run) => Some(run),
            Truth::Reference(_) => None,
        }
    }
}

/// The observations of a 6-DOF run: both angles of xi_6 at each sample.
pub fn sixdof_observations(run: &Run) -> Vec<Observation> {
    run.samples
        .iter()
        .map(|s| Observation::complete(s.t_s, s.xi))
        .collect()
}

/// The uniform grid from 0 that holds every time in `times`, and each
/// time's index on it; `None` when there is none (spacing: the smallest gap,
/// or the first time when there is one point).
pub(crate) fn common_grid(times: &[f64]) -> Option<(TimeGrid, Vec<usize>)> {
    let mut dt = times
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if let Some(&first) = times.first()
        && first > 0.0
    {
        dt = dt.min(first);
    }
    if !(dt.is_finite() && dt > 0.0) {
        return None;
    }
    let mut index = Vec::with_capacity(times.len());
    for &t in times {
        // NaN too: no comparison places it on a grid, and `as usize` would
        // make it point 0.
        if !(t.is_finite() && t >= 0.0) {
            return None;
        }
        let k = (t / dt).round();
        if (k * dt - t).abs() > 1e-6 * dt || k > flight::MAX_POINTS as f64 {
            return None;
        }
        index.push(k as usize);
    }
    let last = *index.last()?;
    let grid = TimeGrid::with_len(0.0, dt, last + 1).ok()?;
    Some((grid, index))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_with_a_gap_is_found_and_irregular_times_have_none() {
        let times = [0.0, 0.05, 0.15, 0.2, 1.1];
        let (grid, index) = common_grid(&times).unwrap();
        assert_eq!(index, vec![0, 1, 3, 4, 22]);
        assert!((grid.dt_s() - 0.05).abs() < 1e-15);
        assert!(common_grid(&[0.0, 0.05, 0.12]).is_none());
        assert!(common_grid(&[0.0, f64::NAN, 0.1]).is_none());
        let (_, index) = common_grid(&[0.3, 0.6]).unwrap();
        assert_eq!(index, vec![1, 2]);
    }
}

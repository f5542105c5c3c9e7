//! Output times: a uniform grid ([`TimeGrid`]) or any strictly increasing
//! list of times ([`TimeList`], the instants of a measured history, which
//! range stations do not space evenly). The 6-DOF's output is taken at
//! either ([`OutputTimes`]).

use crate::fmt::Num;
use crate::grid::{MAX_POINTS, TimeGrid};

/// A list of times that cannot be used: the entry (from 0, where the rule
/// is about one), the rule and the offending value.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error(
    "output times{}: must be {rule}, got {}",
    index.map_or(String::new(), |k| format!("[{k}]")),
    Num(*value)
)]
pub struct TimeListError {
    /// The entry.
    pub(crate) index: Option<usize>,
    /// The rule broken, phrased to follow "must be".
    pub(crate) rule: &'static str,
    /// The offending value (the length for a length rule).
    pub(crate) value: f64,
}

/// A strictly increasing list of finite times (s), 1 to [`MAX_POINTS`]
/// long. Always valid.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeList {
    t_s: Vec<f64>,
}

impl TimeList {
    /// Checks and holds `t_s`.
    pub fn new(t_s: Vec<f64>) -> Result<Self, TimeListError> {
        if t_s.is_empty() || t_s.len() > MAX_POINTS {
            return Err(TimeListError {
                index: None,
                rule: "1 to 10,000,000 times long",
                value: t_s.len() as f64,
            });
        }
        for (k, &t) in t_s.iter().enumerate() {
            if !t.is_finite() {
                return Err(TimeListError {
                    index: Some(k),
                    rule: "finite",
                    value: t,
                });
            }
            if k > 0 && t <= t_s[k - 1] {
                return Err(TimeListError {
                    index: Some(k),
                    rule: "greater than the time before it (strictly increasing)",
                    value: t,
                });
            }
        }
        Ok(Self { t_s })
    }
}

/// Where a run's output is taken: on a uniform grid, or at a list of
/// times.
#[derive(Debug, Clone, PartialEq)]
pub enum OutputTimes {
    /// t0 + k dt.
    Grid(TimeGrid),
    /// Any strictly increasing times.
    List(TimeList),
}

impl OutputTimes {
    /// The number of times (at least 1).
    pub fn len(&self) -> usize {
        match self {
            OutputTimes::Grid(g) => g.len(),
            OutputTimes::List(l) => l.t_s.len(),
        }
    }

    /// Never empty.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Time `k` (s).
    #[inline]
    pub fn time(&self, k: usize) -> f64 {
        match self {
            OutputTimes::Grid(g) => g.time(k),
            OutputTimes::List(l) => l.t_s[k],
        }
    }

    /// The first time.
    pub fn t0_s(&self) -> f64 {
        self.time(0)
    }

    /// The spacing of a uniform grid (`None` for a list).
    pub fn uniform_dt_s(&self) -> Option<f64> {
        match self {
            OutputTimes::Grid(g) => Some(g.dt_s()),
            OutputTimes::List(_) => None,
        }
    }
}

impl From<TimeGrid> for OutputTimes {
    fn from(grid: TimeGrid) -> Self {
        OutputTimes::Grid(grid)
    }
}

impl From<TimeList> for OutputTimes {
    fn from(list: TimeList) -> Self {
        OutputTimes::List(list)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_list_must_be_finite_and_strictly_increasing() {
        assert!(TimeList::new(vec![0.0, 0.013, 0.05]).is_ok());
        let e = TimeList::new(vec![0.0, 0.1, 0.1]).unwrap_err();
        assert_eq!(e.index, Some(2));
        assert!(e.to_string().contains("strictly increasing"), "{e}");
        let e = TimeList::new(vec![0.0, f64::NAN]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "output times[1]: must be finite, got not a number"
        );
        assert!(TimeList::new(vec![]).is_err());
    }

    #[test]
    fn a_grid_and_its_list_give_the_same_times() {
        let g = TimeGrid::new(0.0, 1.1, 0.05).unwrap();
        let list = TimeList::new(g.times().collect()).unwrap();
        let (a, b) = (OutputTimes::from(g), OutputTimes::from(list));
        assert_eq!(a.len(), b.len());
        assert!((0..a.len()).all(|k| a.time(k).to_bits() == b.time(k).to_bits()));
        assert_eq!(a.uniform_dt_s(), Some(0.05));
        assert_eq!(b.uniform_dt_s(), None);
    }
}

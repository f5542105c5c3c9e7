//! The four forms of the solution that the report gives.

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Which form of the closed-form solution to evaluate.
///
/// | method | roots | arms |
/// |---|---|---|
/// | `exact` | exact (78) | (83), (88), (89) with the exact roots |
/// | `vaughn-full` | Vaughn (129), (130) | (83), (88), (89) with Vaughn's roots, i.e. (123)-(128) |
/// | `vaughn-simplified` | Vaughn (129), (130) | damping dropped in the arms, (131)-(136) |
/// | `epicyclic` | Vaughn (129), (130) | as simplified, without the trim arm, (137)-(140) |
///
/// In every method the arms then turn and grow as e^{(lambda + i w) t}; the
/// simplified and epicyclic forms drop lambda only inside the arm formulas.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Exact complex roots and arms.
    Exact,
    /// Vaughn's approximate roots in the exact arm formulas.
    VaughnFull,
    /// Vaughn's roots with the damping dropped inside the arms.
    VaughnSimplified,
    /// Vaughn's simplified arms without the trim arm (delta = 0 motion).
    Epicyclic,
}

impl Method {
    /// All methods, in the order reports list them.
    pub const ALL: [Method; 4] = [
        Method::Exact,
        Method::VaughnFull,
        Method::VaughnSimplified,
        Method::Epicyclic,
    ];

    /// The method's name as used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::VaughnFull => "vaughn-full",
            Method::VaughnSimplified => "vaughn-simplified",
            Method::Epicyclic => "epicyclic",
        }
    }

    /// The report equations this method implements.
    pub fn equations(self) -> &'static str {
        match self {
            Method::Exact => "(78), (83), (88), (89)",
            Method::VaughnFull => "(129), (130) in (83), (88), (89) = (123)-(128)",
            Method::VaughnSimplified => "(129), (130), (131)-(136)",
            Method::Epicyclic => "(129), (130), (137)-(140)",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An unknown method name.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown method `{0}`; expected one of exact, vaughn-full, vaughn-simplified, epicyclic")]
pub struct UnknownMethod(pub String);

impl FromStr for Method {
    type Err = UnknownMethod;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownMethod(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_is_an_error() {
        for m in Method::ALL {
            assert_eq!(m.name().parse::<Method>(), Ok(m));
        }
        let err = "vaughn".parse::<Method>().unwrap_err();
        assert!(err.to_string().contains("unknown method `vaughn`"), "{err}");
    }
}

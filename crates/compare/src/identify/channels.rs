//! What an identification measures: its channels (the history's angles,
//! in its form, and the position), each station's measured values and the
//! 6-DOF's at it, in residual order, and the scale below which a channel's
//! residuals are the 6-DOF's own accuracy (docs/model.md §22).

use super::spec::Spec;
use case::history::{AngleForm, RangeRecord};

/// Residual rms (rad; for positions, relative to the largest) below which
/// the data are matched to the 6-DOF's accuracy.
pub(crate) const EXACT_RMS_RAD: f64 = 1e-8;

/// The scale of flight `k`'s channel `c`: 1 rad, or its largest position.
pub(crate) fn scale(spec: &Spec, k: usize, c: Channel) -> f64 {
    match c {
        Channel::Angle => 1.0,
        Channel::Position => spec.flights[k]
            .history
            .records
            .iter()
            .flat_map(|r| r.position.iter().flatten())
            .fold(1.0_f64, |m, v| m.max(v.abs())),
    }
}

/// What a residual measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Channel {
    /// An angle of the history's form (rad).
    Angle,
    /// A position component (the case's length unit).
    Position,
}

impl Channel {
    /// Both, in the order of [`Sigmas`].
    pub(crate) const ALL: [Channel; 2] = [Channel::Angle, Channel::Position];

    /// Its index in [`Sigmas`].
    pub(crate) fn index(self) -> usize {
        match self {
            Channel::Angle => 0,
            Channel::Position => 1,
        }
    }
}

/// A flight's noise per channel: the angles' (rad) and the positions'
/// (the case's length unit).
pub(crate) type Sigmas = [f64; 2];

/// The measured values of a station, in residual order, with their
/// channels.
pub(crate) fn measured(r: &RangeRecord) -> impl Iterator<Item = (Channel, f64)> + '_ {
    r.angles_rad
        .iter()
        .flatten()
        .map(|&v| (Channel::Angle, v))
        .chain(r.position.iter().flatten().map(|&v| (Channel::Position, v)))
}

/// The 6-DOF's values at a station, in residual order: the form's angles
/// and the position, where the station has them.
pub(crate) fn predicted<'a>(
    form: AngleForm,
    r: &'a RangeRecord,
    s: &'a sixdof::Sample,
) -> impl Iterator<Item = f64> + 'a {
    let angles = match form {
        AngleForm::Aerodynamic => [s.alpha_rad, s.beta_rad],
        AngleForm::Total => [s.xi.im, s.xi.re],
        AngleForm::Body => [s.pitch_rad(), s.yaw_rad()],
    };
    let angles = r
        .angles_rad
        .iter()
        .zip(angles)
        .filter_map(|(m, v)| m.map(|_| v));
    let position = r
        .position
        .iter()
        .zip(s.position)
        .filter_map(|(m, v)| m.map(|_| v));
    angles.chain(position)
}

//! The ode_solvers system that Dopri5 and Rk4 integrate: the scaled state
//! z = y / s of a [`Dynamics`], whose right-hand side records a failure
//! (handing the solver NaN) and whose `solout` runs the state check after
//! every accepted step (see the parent module's table). DOP853 needs none
//! of it: it weighs each component in its own error norm
//! ([`super::dop853`]).

use super::failure::{IntegrationFailure, NonFinite};
use super::{Dynamics, Solved};
use nalgebra::SVector;
use ode_solvers::dop_shared::System;
use std::cell::Cell;

/// The ode_solvers system: the scaled state z = y / s in time units of
/// `time_unit` seconds from `t0`.
pub(super) struct Scaled<'a, D: Dynamics<N>, const N: usize> {
    pub(super) dynamics: &'a D,
    pub(super) t0: f64,
    pub(super) time_unit: f64,
    pub(super) scale: SVector<f64, N>,
    /// time_unit / scale, the factor from dy/dt to dz/dtau.
    pub(super) rate_factor: SVector<f64, N>,
    /// The last failure of the right-hand side or of a state check.
    pub(super) failure: &'a Cell<Option<(f64, D::Failure)>>,
    /// Set when a state check failed: the run stops.
    pub(super) stopped: &'a Cell<bool>,
}

// Manual impls: every field is Copy whatever D is.
impl<D: Dynamics<N>, const N: usize> Clone for Scaled<'_, D, N> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<D: Dynamics<N>, const N: usize> Copy for Scaled<'_, D, N> {}

impl<D: Dynamics<N>, const N: usize> Scaled<'_, D, N> {
    fn time(&self, tau: f64) -> f64 {
        self.t0 + tau * self.time_unit
    }

    fn unscale(&self, z: &SVector<f64, N>) -> SVector<f64, N> {
        z.component_mul(&self.scale)
    }

    /// dz/dtau at (tau, z). A rate that is not finite (equations of
    /// motion that overflow, or a NaN out of a table at a state gone
    /// wrong) is the failure [`NonFinite`] of the state it leads to, never
    /// a NaN handed on to the next stage as if it were a number.
    pub(super) fn rate(
        &self,
        tau: f64,
        z: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, D::Failure> {
        let dy = self.dynamics.derivative(self.time(tau), &self.unscale(z))?;
        NonFinite::check(&dy)?;
        Ok(dy.component_mul(&self.rate_factor))
    }
}

impl<D: Dynamics<N>, const N: usize> System<f64, SVector<f64, N>> for Scaled<'_, D, N> {
    fn system(&self, tau: f64, z: &SVector<f64, N>, dz: &mut SVector<f64, N>) {
        match self.rate(tau, z) {
            Ok(rate) => *dz = rate,
            Err(failure) => {
                // Keep the first failure since the last accepted step: later
                // ones follow from the NaN handed back here.
                if self.failure.get().is_none() {
                    self.failure.set(Some((self.time(tau), failure)));
                }
                // NaN makes the error estimate NaN, which ode_solvers'
                // controller rejects, retrying with a third of the step.
                dz.fill(f64::NAN);
            }
        }
    }

    fn solout(&mut self, tau: f64, z: &SVector<f64, N>, _dz: &SVector<f64, N>) -> bool {
        let t = self.time(tau);
        if let Some(component) = z.iter().position(|v| !v.is_finite()) {
            // A fixed-step method carried a failed evaluation into the state:
            // stop, keeping the failure that caused it.
            if self.failure.get().is_none() {
                self.failure.set(Some((t, NonFinite { component }.into())));
            }
            self.stopped.set(true);
            return true;
        }
        match self.dynamics.check_state(t, &self.unscale(z)) {
            Ok(()) => {
                // The step was accepted: a failure recorded in one of its
                // rejected trials was avoided by the smaller step.
                self.failure.set(None);
                false
            }
            Err(failure) => {
                self.failure.set(Some((t, failure)));
                self.stopped.set(true);
                true
            }
        }
    }
}

/// Runs `method` on the scaled system of `dynamics` (time in units of
/// `time_unit` seconds from `t0`) from y0 / s, and returns the states
/// unscaled, with a failure the right-hand side or a state check recorded
/// as the reason the run ended, and that failure (the reason a state that
/// is not finite gives).
pub(super) fn solve<D: Dynamics<N>, const N: usize>(
    dynamics: &D,
    scale: &SVector<f64, N>,
    y0: &SVector<f64, N>,
    (t0, time_unit): (f64, f64),
    method: impl FnOnce(Scaled<'_, D, N>, SVector<f64, N>) -> Solved<N, D::Failure>,
) -> (Solved<N, D::Failure>, Option<D::Failure>) {
    let failure = Cell::new(None);
    let stopped = Cell::new(false);
    let system = Scaled {
        dynamics,
        t0,
        time_unit,
        scale: *scale,
        rate_factor: scale.map(|s| time_unit / s),
        failure: &failure,
        stopped: &stopped,
    };
    let Solved { zs, stats, error } = method(system, y0.component_div(scale));
    let recorded = failure.get();
    let as_dynamics = |(t_s, failure)| IntegrationFailure::Dynamics {
        t_s,
        failure,
        stats,
    };
    let error = match (error, stopped.get(), recorded) {
        // A failure recorded by the right-hand side explains an underflow.
        (Err(e), _, recorded) => Err(recorded.map_or(e, as_dynamics)),
        (Ok(()), true, Some(recorded)) => Err(as_dynamics(recorded)),
        (Ok(()), _, _) => Ok(()),
    };
    let zs = zs.iter().map(|z| z.component_mul(scale)).collect();
    (Solved { zs, stats, error }, recorded.map(|(_, f)| f))
}

//! The ode_solvers system every method integrates: the scaled state
//! z = y / s of a [`Dynamics`], whose right-hand side records a failure
//! (handing the solver NaN) and whose `solout` runs the state check after
//! every accepted step (see the parent module's table).

use super::Dynamics;
use super::dense::{self, GridOutput, Stop};
use super::failure::NonFinite;
use nalgebra::SVector;
use ode_solvers::dop_shared::System;
use std::cell::{Cell, RefCell};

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
    /// The grid output of a single-solve Dop853 run (see [`dense`]), fed
    /// by every evaluation and every accepted step; `None` for the other
    /// methods.
    pub(super) output: Option<&'a RefCell<GridOutput<N>>>,
    /// Set when the stages did not come in the order [`dense`] expects.
    pub(super) stage_order: &'a Cell<bool>,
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
        if let Some(output) = self.output {
            output.borrow_mut().log.push(tau, dz);
        }
    }

    fn solout(&mut self, tau: f64, z: &SVector<f64, N>, dz: &SVector<f64, N>) -> bool {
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
                let Some(output) = self.output else {
                    return false;
                };
                let mut output = output.borrow_mut();
                match output.accept((tau, z, dz), |tau, z| self.rate(tau, z)) {
                    Ok(()) => output.steps_in_solve >= dense::STEPS_PER_SOLVE,
                    Err(Stop::StageOrder) => {
                        self.stage_order.set(true);
                        true
                    }
                    Err(Stop::Rate(tau, failure)) => {
                        self.failure.set(Some((self.time(tau), failure)));
                        self.stopped.set(true);
                        true
                    }
                }
            }
            Err(failure) => {
                self.failure.set(Some((t, failure)));
                self.stopped.set(true);
                true
            }
        }
    }
}

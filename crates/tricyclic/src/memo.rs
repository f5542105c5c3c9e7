//! The memo of a run of solutions at constant N1 and N2 (docs/model.md
//! §18: the piecewise theory's segments at constant coefficients, where
//! only the trim's phase, the path turn and the start change from segment
//! to segment): the exact roots (78), the arms' checks of them (83), and
//! the exponentials e^{m t} of the segment ends, each computed once and
//! returned bit for bit as the computation would give it; and the memo of
//! the last run of a theory along the flight ([`RunMemo`]), which the
//! conditions keep.

use crate::arms::{Arms, free_arms, trim_arm_of_checked_roots};
use crate::coefficients::Coefficients;
use crate::error::Result;
use crate::initial::InitialYaw;
use crate::roots::Roots;
use num_complex::Complex64;
use std::sync::{Arc, Mutex};

/// What repeats along a run of solutions at constant N1 and N2 (the
/// piecewise theory at constant coefficients, where only the trim's phase,
/// the path turn and the start change from segment to segment), computed
/// once: the exact roots (78), the checks the arms make of them, and the
/// exponentials e^{m t} of the segment ends. Each is a function of the
/// inputs it is keyed on, bit for bit, so the memo returns exactly what the
/// computation would.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct RootsMemo {
    /// (N1, N2) and their exact roots.
    roots: Option<(Complex64, Complex64, Roots)>,
    /// Roots and p that passed the distinct-root and roll-resonance checks
    /// of [`Arms::solve`].
    checked: Option<(Roots, f64)>,
    /// The last exponentials: the bits of (m1, m2, ip, t) and
    /// [e^{m1 t}, e^{m2 t}, e^{ipt}].
    exponentials: [Option<([u64; 7], [Complex64; 3])>; EXPONENTIALS_KEPT],
    /// Where the next exponentials go.
    next: usize,
}

/// How many sets of exponentials the memo keeps: the segment lengths of a
/// uniform grid take a few values that differ in their last bits.
const EXPONENTIALS_KEPT: usize = 8;

impl RootsMemo {
    /// [`Roots::exact`] of `c`, reused when N1 and N2 are those of the last
    /// call.
    pub fn exact(&mut self, c: &Coefficients) -> Roots {
        let (n1, n2) = (c.n1(), c.n2());
        if let Some((a, b, roots)) = self.roots
            && a == n1
            && b == n2
        {
            return roots;
        }
        let roots = Roots::exact(c);
        self.roots = Some((n1, n2, roots));
        roots
    }

    /// [`Arms::solve`], its checks of the roots skipped when
    /// these roots and p passed them before (they depend on nothing else).
    pub fn arms(
        &mut self,
        roots: &Roots,
        n3: Complex64,
        p_rad_s: f64,
        ic: &InitialYaw,
    ) -> Result<Arms> {
        let same = |(r, p): (Roots, f64)| r == *roots && p.to_bits() == p_rad_s.to_bits();
        if n3 != Complex64::new(0.0, 0.0) && self.checked.is_some_and(same) {
            let k3 = trim_arm_of_checked_roots(roots, n3, p_rad_s);
            let (k1, k2) = free_arms(roots, k3, p_rad_s, ic);
            return Ok(Arms { k1, k2, k3 });
        }
        let arms = Arms::solve(roots, n3, p_rad_s, ic)?;
        if n3 != Complex64::new(0.0, 0.0) {
            // Both checks ran and passed.
            self.checked = Some((*roots, p_rad_s));
        }
        Ok(arms)
    }

    /// [e^{m1 t}, e^{m2 t}, e^{ipt}] for the exponents `m` = [m1, m2, ip],
    /// reused when the exponents and t are those of a recent call.
    pub(crate) fn exponentials(&mut self, m: &[Complex64; 3], t_s: f64) -> [Complex64; 3] {
        let key = [m[0].re, m[0].im, m[1].re, m[1].im, m[2].re, m[2].im, t_s].map(f64::to_bits);
        if let Some((_, e)) = self.exponentials.iter().flatten().find(|(k, _)| *k == key) {
            return *e;
        }
        let e = [(m[0] * t_s).exp(), (m[1] * t_s).exp(), (m[2] * t_s).exp()];
        self.exponentials[self.next] = Some((key, e));
        self.next = (self.next + 1) % EXPONENTIALS_KEPT;
        e
    }
}

/// The last run of a theory along the flight of one set of conditions (the
/// piecewise theory, the amplitude equations), kept so that the reports
/// that need it (the budget's step, the extended theory, the theory report,
/// the amplitude plane's flown arms, the modes along the flight) solve it
/// once. Keyed on everything a run depends on besides the conditions, which
/// never change (they have no setter). A clone starts empty; the memo takes
/// no part in the conditions' equality.
pub(crate) struct RunMemo<K, T>(Mutex<Option<(K, Arc<T>)>>);

impl<K: PartialEq + Clone, T> RunMemo<K, T> {
    /// The run for `key`, solved by `solve` unless it is the last one kept
    /// (an error is not kept).
    pub(crate) fn get_or(&self, key: K, solve: impl FnOnce() -> Result<T>) -> Result<Arc<T>> {
        if let Some((k, run)) = self.0.lock().ok().and_then(|m| m.clone())
            && k == key
        {
            return Ok(run);
        }
        let run = Arc::new(solve()?);
        if let Ok(mut m) = self.0.lock() {
            *m = Some((key, Arc::clone(&run)));
        }
        Ok(run)
    }
}

impl<K, T> Default for RunMemo<K, T> {
    fn default() -> Self {
        Self(Mutex::new(None))
    }
}

impl<K, T> Clone for RunMemo<K, T> {
    fn clone(&self) -> Self {
        Self::default()
    }
}

impl<K, T> PartialEq for RunMemo<K, T> {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl<K, T> std::fmt::Debug for RunMemo<K, T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("RunMemo")
    }
}

//! `history.csv` of a comparison: the theory and its truth at every time
//! compared, one row each.
//!
//! Columns: `t_s,alpha_theory_deg,beta_theory_deg`, the truth's angles,
//! `err_deg`, the truth's total-angle form, then `err_<method>_deg` for
//! every method (with `-` written `_`) and
//! `alpha_extended_deg,beta_extended_deg,err_extended_deg` (the extended
//! theory). The theory columns are the chosen method's; every error is
//! |xi_theory - xi| against the truth's compared xi; a value that is
//! undefined (a method without a solution) is an empty cell.
//!
//! | truth | its angles | after `err_deg` |
//! |---|---|---|
//! | the 6-DOF | `alpha_6dof_deg,beta_6dof_deg,total_angle_6dof_deg`: alpha = atan2(w_nr, u), beta = asin(v_nr/V) in the non-rolling frame, and alpha_t | `xi_beta_6dof_deg,xi_alpha_6dof_deg`: xi_6 in total-angle form, which the errors are taken against |
//! | a reference | `alpha_reference_deg,beta_reference_deg` | nothing |

use super::cells::defined;
use super::columns::method_stem;
use super::comparison::Comparison;
use super::truth::Truth;
use num_complex::Complex64;
use std::io::Write;
use tricyclic::Method;

/// The header of `history.csv` for `truth`.
fn header(truth: &Truth) -> Vec<String> {
    let (angles, after): (&[&str], &[&str]) = match truth {
        Truth::Sixdof(_) => (
            &["alpha_6dof_deg", "beta_6dof_deg", "total_angle_6dof_deg"],
            &["xi_beta_6dof_deg", "xi_alpha_6dof_deg"],
        ),
        Truth::Reference(_) => (&["alpha_reference_deg", "beta_reference_deg"], &[]),
    };
    let mut h: Vec<String> = ["t_s", "alpha_theory_deg", "beta_theory_deg"]
        .iter()
        .chain(angles)
        .chain(&["err_deg"])
        .chain(after)
        .map(|c| (*c).to_owned())
        .collect();
    h.extend(Method::ALL.map(|m| format!("err_{}_deg", method_stem(m))));
    h.extend(
        [
            "alpha_extended_deg",
            "beta_extended_deg",
            "err_extended_deg",
        ]
        .map(String::from),
    );
    h
}

/// Writes `history.csv` of `cmp` (module docs).
pub(crate) fn write(cmp: &Comparison<'_>, out: impl Write) -> std::io::Result<()> {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(header(&cmp.truth))?;
    let chosen = &cmp.chosen().xi;
    let others: Vec<Option<&[Complex64]>> = Method::ALL
        .iter()
        .map(|m| cmp.methods[m].as_ref().ok().map(|h| h.xi.as_slice()))
        .collect();
    let extended = cmp.extended_xi();
    let mut row: Vec<f64> = Vec::new();
    for (k, (&t, &truth)) in cmp.times.iter().zip(&cmp.truth_xi).enumerate() {
        let th = chosen[k];
        row.clear();
        row.extend([t, th.im.to_degrees(), th.re.to_degrees()]);
        let err = (th - truth).norm().to_degrees();
        match &cmp.truth {
            Truth::Sixdof(run) => {
                let s = &run.samples[k];
                row.extend([
                    s.alpha_rad.to_degrees(),
                    s.beta_rad.to_degrees(),
                    s.total_angle_rad.to_degrees(),
                    err,
                    s.xi.re.to_degrees(),
                    s.xi.im.to_degrees(),
                ]);
            }
            Truth::Reference(_) => {
                row.extend([truth.im.to_degrees(), truth.re.to_degrees(), err]);
            }
        }
        row.extend(
            others
                .iter()
                .map(|xi| xi.map_or(f64::NAN, |xi| (xi[k] - truth).norm().to_degrees())),
        );
        let ext = extended.map_or(Complex64::new(f64::NAN, f64::NAN), |xi| xi[k]);
        row.extend([
            ext.im.to_degrees(),
            ext.re.to_degrees(),
            (ext - truth).norm().to_degrees(),
        ]);
        w.serialize(row.iter().map(|&x| defined(x)).collect::<Vec<_>>())?;
    }
    w.flush()
}

//! `tricyclic_compare._native`: the extension module under the Python
//! package `tricyclic_compare` (python/tricyclic_compare/__init__.py holds
//! the documented API). Every function calls `compare::api`, the commands'
//! own results in memory, and hands back the JSON the command prints (as
//! the objects `json.loads` would make of it) and the columns of the CSV
//! it writes, as NumPy arrays: the numbers are the command's to the bit. Long work runs with
//! the interpreter detached (other Python threads go on) and on rayon.
//! Every error is a Python exception carrying the command line's message;
//! a panic (a bug) is caught by PyO3 and raised as PanicException, never
//! aborting the interpreter.

use ::compare::api::{
    self, Cancel, Column, Columns, FitOptions, FitOptionsError, FitTerms, Method, Model, SweepRun,
    ValidCase,
};
use numpy::{IntoPyArray, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{RecvTimeoutError, channel};
use std::time::Duration;

create_exception!(
    _native,
    TricyclicError,
    PyValueError,
    "Any error of tricyclic_compare, with the command line's message."
);
create_exception!(
    _native,
    CaseError,
    TricyclicError,
    "A case that cannot be read, breaks a rule, or that a model cannot solve or run."
);
create_exception!(
    _native,
    FitError,
    TricyclicError,
    "A history that cannot be fitted."
);
create_exception!(
    _native,
    SweepError,
    TricyclicError,
    "A sweep file that cannot be read or run."
);
create_exception!(
    _native,
    IdentifyError,
    TricyclicError,
    "A fit file that cannot be read, or an identification that cannot start."
);

/// The whole error chain, as the command line prints it.
fn message(e: &anyhow::Error) -> String {
    format!("{e:#}")
}

fn case_err(e: anyhow::Error) -> PyErr {
    CaseError::new_err(message(&e))
}

/// How often a long call looks for Ctrl-C (Python's signal handlers run
/// only when the interpreter is asked).
const SIGNAL_POLL: Duration = Duration::from_millis(50);

/// `work()`, run on a thread of its own with the interpreter detached (other
/// Python threads go on), while this thread asks Python every
/// [`SIGNAL_POLL`] whether a signal came. On Ctrl-C (or any signal handler
/// that raises) its exception, `KeyboardInterrupt`, is raised at once:
/// with `cancel`, the work is asked to stop and waited for (a sweep stops
/// between points, its journal kept; an identification before its next
/// 6-DOF run), so that nothing runs on or writes after the call returns;
/// without, the work (one case's comparison, fit or run, which writes
/// nothing) finishes on its thread and its result is dropped. A panic in
/// the work (a bug) is raised as PanicException, as PyO3 raises one.
fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    cancel: Option<&Cancel>,
    work: impl FnOnce() -> T + Send + 'static,
) -> PyResult<T> {
    let (tx, rx) = channel();
    let worker = std::thread::Builder::new()
        .name("tricyclic-compare".to_owned())
        .spawn(move || {
            // The receiver gone (the caller interrupted) is no error.
            let _ = tx.send(work());
        })
        .map_err(|e| TricyclicError::new_err(format!("cannot start a worker thread: {e}")))?;
    let mut rx = rx;
    loop {
        // The receiver moves to the detached closure and back (it may be
        // sent, not shared, between threads).
        let (got, back) = py.detach(move || (rx.recv_timeout(SIGNAL_POLL), rx));
        rx = back;
        match got {
            Ok(v) => {
                // It has sent its result: it is returning.
                let _ = py.detach(|| worker.join());
                return Ok(v);
            }
            Err(RecvTimeoutError::Timeout) => {
                if let Err(e) = py.check_signals() {
                    if let Some(cancel) = cancel {
                        cancel.cancel();
                        let _ = py.detach(|| worker.join());
                    }
                    return Err(e);
                }
            }
            Err(RecvTimeoutError::Disconnected) => {
                let payload = match py.detach(|| worker.join()) {
                    Err(payload) => payload,
                    Ok(()) => Box::new("the worker thread ended without a result"),
                };
                let why = payload
                    .downcast_ref::<&str>()
                    .map(|s| (*s).to_owned())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown cause".to_owned());
                return Err(pyo3::panic::PanicException::new_err(why));
            }
        }
    }
}

/// A validated case.
#[pyclass(name = "_Case", module = "tricyclic_compare._native", frozen)]
struct PyCase {
    /// Shared, so that work on a thread of its own takes it without a copy.
    case: std::sync::Arc<ValidCase>,
}

#[pymethods]
impl PyCase {
    /// The case's name.
    #[getter]
    fn name(&self) -> &str {
        self.case.name()
    }

    /// The case as JSON (every default filled in, its deck inline).
    fn to_json(&self) -> PyResult<String> {
        let v = api::case_value(&self.case).map_err(case_err)?;
        serde_json::to_string(&v).map_err(|e| CaseError::new_err(e.to_string()))
    }

    /// The case as TOML text.
    fn to_toml(&self) -> PyResult<String> {
        let v = api::case_value(&self.case).map_err(case_err)?;
        toml::to_string(&v).map_err(|e| CaseError::new_err(e.to_string()))
    }

    /// The case with the values of the JSON object `values` (dotted paths).
    /// `values`: (dotted path, value) pairs, the values plain Python
    /// (the package turns NumPy's into them).
    fn with_values(&self, values: Vec<(String, Bound<'_, PyAny>)>) -> PyResult<PyCase> {
        let mut list = Vec::with_capacity(values.len());
        for (path, v) in values {
            let at = format!("with_values: {path}");
            list.push((path, toml_value(&v, &at, 0)?));
        }
        let case = api::with_values(&self.case, &list).map_err(case_err)?;
        Ok(PyCase { case: case.into() })
    }
}

/// `case` with the folder its files were found relative to made
/// absolute, so that a deck file `with_values` (or a sweep over it) names
/// is found beside the case's own whatever the current folder is by then:
/// the folder the case was made in for one given none.
fn anchored(case: ValidCase) -> ValidCase {
    let folder = case.folder();
    let absolute = if folder.as_os_str().is_empty() {
        std::env::current_dir()
    } else {
        std::path::absolute(folder)
    };
    match absolute {
        Ok(f) => case.in_folder(f),
        // No current folder (removed): files are found as given.
        Err(_) => case,
    }
}

#[pyfunction]
fn case_load(py: Python<'_>, path: PathBuf) -> PyResult<PyCase> {
    let case = py
        .detach(|| ValidCase::load(&path))
        .map_err(|e| CaseError::new_err(e.to_string()))?;
    Ok(PyCase {
        case: anchored(case).into(),
    })
}

#[pyfunction]
#[pyo3(signature = (text, folder=None))]
fn case_from_toml(text: &str, folder: Option<PathBuf>) -> PyResult<PyCase> {
    let folder = folder.unwrap_or_default();
    let case =
        ValidCase::from_toml_in(text, &folder).map_err(|e| CaseError::new_err(e.to_string()))?;
    Ok(PyCase {
        case: anchored(case).into(),
    })
}

#[pyfunction]
#[pyo3(signature = (table, folder=None))]
fn case_from_dict(table: Bound<'_, PyAny>, folder: Option<PathBuf>) -> PyResult<PyCase> {
    let value = toml_value(&table, "the case", 0)?;
    let case = api::case_from_value(value, &folder.unwrap_or_default()).map_err(case_err)?;
    Ok(PyCase {
        case: anchored(case).into(),
    })
}

/// The most levels of lists and tables in a value from Python (a case
/// file's deepest, a deck's rows in a list, is three).
const MAX_VALUE_DEPTH: usize = 32;

/// A plain Python value (bool, int, float, str, list or tuple, dict with
/// str keys) as the TOML value a case file would hold, `at` naming it in
/// messages: the command line's rules then judge it (a NaN is "not a
/// number" at its field), and what no case file can hold is said so.
fn toml_value(v: &Bound<'_, PyAny>, at: &str, depth: usize) -> PyResult<toml::Value> {
    use pyo3::exceptions::PyTypeError;
    use pyo3::types::{PyBool, PyFloat, PyInt, PyString, PyTuple};
    if depth > MAX_VALUE_DEPTH {
        return Err(CaseError::new_err(format!(
            "{at}: nested more than {MAX_VALUE_DEPTH} lists or tables deep; no case field is"
        )));
    }
    if v.is_none() {
        return Err(CaseError::new_err(format!(
            "{at}: None is not a value; leave the key out for its default"
        )));
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return v.extract::<i64>().map(toml::Value::Integer).map_err(|_| {
            CaseError::new_err(format!(
                "{at}: the integer {v} is beyond a 64-bit integer, the most a case file holds"
            ))
        });
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return v.extract::<String>().map(toml::Value::String).map_err(|_| {
            CaseError::new_err(format!(
                "{at}: text that is not valid Unicode (a lone surrogate)"
            ))
        });
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in v.try_iter()?.enumerate() {
            items.push(toml_value(&item?, &format!("{at}[{i}]"), depth + 1)?);
        }
        return Ok(toml::Value::Array(items));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut table = toml::map::Map::new();
        for (k, item) in d.iter() {
            let Ok(key) = k.extract::<String>() else {
                return Err(PyTypeError::new_err(format!(
                    "{at}: a key must be a str, got {}",
                    k.get_type().name()?
                )));
            };
            let inner = format!("{at}.{key}");
            table.insert(key, toml_value(&item, &inner, depth + 1)?);
        }
        return Ok(toml::Value::Table(table));
    }
    Err(PyTypeError::new_err(format!(
        "{at}: a {} is not a case value (numbers, text, booleans, lists and dicts are)",
        v.get_type().name()?
    )))
}

fn model_of(name: &str) -> PyResult<Model> {
    name.parse::<Model>()
        .map_err(|e| CaseError::new_err(format!("model: {e}")))
}

fn method_of(name: &str) -> PyResult<Method> {
    name.parse::<Method>()
        .map_err(|e| CaseError::new_err(format!("method: {e}")))
}

/// A JSON value as the Python object `json.loads` would make of its text
/// (the same floats: serde_json's text round-trips them exactly), built
/// directly, which is several times faster than parsing.
fn to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => pyo3::types::PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => i.into_pyobject(py)?.into_any(),
            (None, Some(u)) => u.into_pyobject(py)?.into_any(),
            // Not an integer: a finite f64 (serde_json holds no NaN).
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => pyo3::types::PyString::new(py, s).into_any(),
        Value::Array(a) => {
            let items = a
                .iter()
                .map(|x| to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// The columns as a dict of arrays (text columns as lists of str).
fn columns_dict<'py>(py: Python<'py>, columns: Columns) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, c) in columns {
        match c {
            Column::Numbers(v) => d.set_item(name, v.into_pyarray(py))?,
            Column::Text(v) => d.set_item(name, PyList::new(py, v)?)?,
        }
    }
    Ok(d)
}

#[pyfunction]
fn theory<'py>(
    py: Python<'py>,
    case: &PyCase,
    model: &str,
    method: &str,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyDict>)> {
    let (model, method) = (model_of(model)?, method_of(method)?);
    let (json, _, columns) = py
        .detach(|| api::theory(&case.case, model, method))
        .map_err(case_err)?;
    Ok((to_py(py, &json)?, columns_dict(py, columns)?))
}

#[pyfunction]
fn theory_at<'py>(
    py: Python<'py>,
    case: &PyCase,
    model: &str,
    method: &str,
    t_s: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, numpy::PyArray1<num_complex::Complex64>>> {
    let (model, method) = (model_of(model)?, method_of(method)?);
    let t: Vec<f64> = t_s.as_array().iter().copied().collect();
    let xi = py
        .detach(|| api::theory_at(&case.case, model, method, &t))
        .map_err(case_err)?;
    Ok(xi.into_pyarray(py))
}

#[pyfunction]
fn sixdof<'py>(
    py: Python<'py>,
    case: &PyCase,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyDict>)> {
    let case = case.case.clone();
    let (json, columns) = interruptible(py, None, move || api::sixdof(&case))?.map_err(case_err)?;
    Ok((to_py(py, &json)?, columns_dict(py, columns)?))
}

#[pyfunction]
#[pyo3(name = "compare")]
fn compare_case<'py>(
    py: Python<'py>,
    case: &PyCase,
    method: &str,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyDict>)> {
    let method = method_of(method)?;
    let case = case.case.clone();
    let (json, columns) =
        interruptible(py, None, move || api::compare(&case, method))?.map_err(case_err)?;
    Ok((to_py(py, &json)?, columns_dict(py, columns)?))
}

#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn fit<'py>(
    py: Python<'py>,
    case: &PyCase,
    t_s: PyReadonlyArray1<'py, f64>,
    alpha_deg: PyReadonlyArray1<'py, f64>,
    beta_deg: PyReadonlyArray1<'py, f64>,
    model: &str,
    trim: bool,
    repose: bool,
    fit_spin: bool,
) -> PyResult<(Bound<'py, PyAny>, PyFit)> {
    let model = model_of(model)?;
    let options = FitOptions {
        terms: FitTerms { trim, repose },
        fit_spin,
    }
    .validate()
    .map_err(|e| match e {
        FitOptionsError::SpinWithoutTrim => FitError::new_err(
            "fit_spin needs the trim arm (p enters only K3 e^{ipt}): keep trim=True",
        ),
    })?;
    let vec = |a: &PyReadonlyArray1<'py, f64>| a.as_array().iter().copied().collect::<Vec<f64>>();
    let (t, a, b) = (vec(&t_s), vec(&alpha_deg), vec(&beta_deg));
    let case = case.case.clone();
    let (json, fit) = interruptible(py, None, move || {
        let angles = api::Angles {
            name: FIT_HISTORY,
            t_s: &t,
            alpha_deg: &a,
            beta_deg: &b,
        };
        api::fit(&case, angles, model, options)
    })?
    .map_err(|e| FitError::new_err(message(&e)))?;
    Ok((to_py(py, &json)?, PyFit { fit }))
}

/// What a fit's report and messages call the history of arrays it was
/// given (the command line names the file).
const FIT_HISTORY: &str = "the arrays t_s, alpha_deg, beta_deg";

/// A fitted tricyclic motion, evaluated at any time.
#[pyclass(name = "_Fit", module = "tricyclic_compare._native", frozen)]
struct PyFit {
    fit: api::Fit,
}

#[pymethods]
impl PyFit {
    /// xi = beta + i alpha (rad) of the fitted motion at the times `t_s`
    /// (finite, which the package checks).
    fn xi<'py>(
        &self,
        py: Python<'py>,
        t_s: PyReadonlyArray1<'py, f64>,
    ) -> Bound<'py, numpy::PyArray1<num_complex::Complex64>> {
        let xi: Vec<num_complex::Complex64> =
            t_s.as_array().iter().map(|&t| self.fit.xi(t)).collect();
        xi.into_pyarray(py)
    }
}

/// A fresh folder under the system's temporary folder.
fn scratch_dir() -> PathBuf {
    static N: AtomicU64 = AtomicU64::new(0);
    std::env::temp_dir().join(format!(
        "tricyclic-compare-py-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ))
}

#[pyfunction]
#[pyo3(signature = (path=None, table=None, base=None, out=None, threads=None, progress=false, resume=false))]
#[allow(clippy::too_many_arguments)]
fn sweep<'py>(
    py: Python<'py>,
    path: Option<PathBuf>,
    table: Option<Bound<'py, PyAny>>,
    base: Option<PyRef<'py, PyCase>>,
    out: Option<PathBuf>,
    threads: Option<usize>,
    progress: bool,
    resume: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let err = |e: anyhow::Error| SweepError::new_err(message(&e));
    let spec = match (&path, table) {
        (Some(p), _) => ::compare::sweep::Sweep::load(p).map_err(err)?,
        (None, Some(t)) => {
            let value = toml_value(&t, "sweep", 0).map_err(|e| {
                // The dict's values judged as a case's are the sweep's.
                if e.is_instance_of::<CaseError>(py) {
                    SweepError::new_err(e.value(py).to_string())
                } else {
                    e
                }
            })?;
            let folder = std::env::current_dir().unwrap_or_default();
            let base = base.as_ref().map(|b| &*b.case);
            ::compare::sweep::Sweep::from_table(value, base, &folder, "sweep").map_err(err)?
        }
        (None, None) => return Err(SweepError::new_err("sweep: give a sweep file or a dict")),
    };
    let cancel = Cancel::default();
    let how = SweepRun {
        threads,
        progress,
        resume,
        cancel: cancel.clone(),
    };
    let columns = interruptible(py, Some(&cancel), move || match &out {
        Some(dir) => api::sweep(&spec, dir, &how),
        None => {
            let dir = scratch_dir();
            let result = api::sweep(&spec, &dir, &how);
            // The scratch folder is the package's own; a failure to
            // remove it leaves a folder in the temporary folder only.
            let _ = std::fs::remove_dir_all(&dir);
            result
        }
    })?;
    columns_dict(py, columns.map_err(err)?)
}

#[pyfunction]
#[pyo3(signature = (path, max_iterations=50))]
fn identify(
    py: Python<'_>,
    path: PathBuf,
    max_iterations: usize,
) -> PyResult<(Bound<'_, PyAny>, bool)> {
    let cancel = Cancel::default();
    let stop = cancel.clone();
    let (json, converged) = interruptible(py, Some(&cancel), move || {
        api::identify(&path, max_iterations, &stop)
    })?
    .map_err(|e| IdentifyError::new_err(message(&e)))?;
    Ok((to_py(py, &json)?, converged))
}

/// The in-process cost of `compare` (s per call, the median of `n` calls):
/// what `tricyclic_compare.compare` costs without Python, for the
/// package's overhead benchmark (bench/overhead.py).
#[pyfunction]
fn time_compare(py: Python<'_>, case: &PyCase, method: &str, n: usize) -> PyResult<f64> {
    let method = method_of(method)?;
    py.detach(|| {
        let mut times = Vec::with_capacity(n.max(1));
        for _ in 0..n.max(1) {
            let start = std::time::Instant::now();
            let result = api::compare(&case.case, method);
            times.push(start.elapsed().as_secs_f64());
            std::hint::black_box(result).map_err(case_err)?;
        }
        times.sort_by(f64::total_cmp);
        Ok(times[times.len() / 2])
    })
}

mod bundled;
use bundled::{bundled_folder, bundled_names};

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<PyCase>()?;
    m.add_class::<PyFit>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("TricyclicError", py.get_type::<TricyclicError>())?;
    m.add("CaseError", py.get_type::<CaseError>())?;
    m.add("FitError", py.get_type::<FitError>())?;
    m.add("SweepError", py.get_type::<SweepError>())?;
    m.add("IdentifyError", py.get_type::<IdentifyError>())?;
    for f in [
        wrap_pyfunction!(case_load, m)?,
        wrap_pyfunction!(case_from_toml, m)?,
        wrap_pyfunction!(case_from_dict, m)?,
        wrap_pyfunction!(theory, m)?,
        wrap_pyfunction!(theory_at, m)?,
        wrap_pyfunction!(sixdof, m)?,
        wrap_pyfunction!(compare_case, m)?,
        wrap_pyfunction!(fit, m)?,
        wrap_pyfunction!(sweep, m)?,
        wrap_pyfunction!(identify, m)?,
        wrap_pyfunction!(time_compare, m)?,
        wrap_pyfunction!(bundled_names, m)?,
        wrap_pyfunction!(bundled_folder, m)?,
    ] {
        m.add_function(f)?;
    }
    Ok(())
}

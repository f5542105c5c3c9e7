"""tricyclic_compare: the closed-form tricyclic theory of a rolling missile's
angular motion (H. R. Vaughn, Sandia SC-M-67-2933, 1968) against a nonlinear
6-DOF, from Python.

Every function gives what the ``tricyclic-compare`` command gives on the same
inputs, to the bit: the reports are the dicts of the command's JSON, the
histories the columns of its CSV files as NumPy arrays (an empty cell is NaN).
Long work runs outside the interpreter lock and on all cores.

>>> import tricyclic_compare as tc
>>> case = tc.cases.load("vaughn1968_tricyclic_3s")   # a bundled case
>>> result = tc.compare(case)
>>> result.summary["error"]["rel_max"]      # doctest: +SKIP
0.0064...

Errors raise :class:`CaseError`, :class:`FitError`, :class:`SweepError` or
:class:`IdentifyError`, all :class:`TricyclicError` and so ``ValueError``,
with the command line's message.
"""

from __future__ import annotations

import html
import json
import os
from typing import Any, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np

from . import _native
from ._native import CaseError, FitError, IdentifyError, SweepError, TricyclicError

__version__: str = _native.__version__

__all__ = [
    "Case",
    "CaseError",
    "Comparison",
    "Fit",
    "FitError",
    "Identification",
    "IdentifyError",
    "SixdofRun",
    "SweepError",
    "Theory",
    "TricyclicError",
    "cases",
    "compare",
    "fit",
    "identify",
    "sixdof",
    "sweep",
    "theory",
]


def __dir__() -> List[str]:
    """The package's API (and its version), not the modules it imports."""
    return sorted(__all__ + ["__version__"])


PathLike = Union[str, "os.PathLike[str]"]


def _floats(name: str, x: Any, error: type) -> np.ndarray:
    """``x`` as a contiguous float64 array, or ``error`` naming ``name``."""
    try:
        return np.ascontiguousarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise error(f"{name}: not an array of numbers: {e}") from None


def _method(function: str, method: Any) -> str:
    """A method's name in either spelling, ``vaughn-full`` (the command
    line's) or ``vaughn_full`` (the columns')."""
    if not isinstance(method, str):
        raise TypeError(f"{function}: method must be a str, got {type(method).__name__}")
    return method.replace("_", "-")


def _threads(threads: Any) -> Optional[int]:
    """``threads`` as the command line's ``--threads`` takes it: None (one
    per core) or an int from 1 to 256, in the command line's words."""
    if threads is None:
        return None
    if isinstance(threads, (bool, np.bool_)) or not isinstance(threads, (int, np.integer)):
        raise TypeError(f"sweep: threads must be an int or None, got {type(threads).__name__}")
    if not 1 <= int(threads) <= 256:
        raise SweepError(f"--threads must be between 1 and 256, got {int(threads)}")
    return int(threads)


#: The most levels of lists and dicts in a value (a case file's deepest, a
#: deck's rows in a list, is three); the native side's bound too.
_MAX_DEPTH = 32


def _plain(at: str, v: Any, depth: int = 0) -> Any:
    """``v`` with NumPy's numbers and arrays as Python's (a 0-d array as its
    number), tuples as lists, recursively; anything else as it is, for the
    native side to judge. Deeper than any case field: CaseError at ``at``."""
    if depth > _MAX_DEPTH:
        raise CaseError(f"{at}: nested more than {_MAX_DEPTH} lists or tables deep; no case field is")
    if isinstance(v, np.ndarray):
        v = v.tolist()
    elif isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, Mapping):
        return {k: _plain(f"{at}.{k}", x, depth + 1) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(f"{at}[{i}]", x, depth + 1) for i, x in enumerate(v)]
    return v


def _dotted(prefix: str, values: Mapping[str, Any], depth: int = 0) -> List[Tuple[str, Any]]:
    """``values`` as (dotted path, plain value) pairs: a nested dict's leaves
    each at its own path, so that it merges into the case's table."""
    if depth > _MAX_DEPTH:
        raise CaseError(f"with_values: {prefix}: nested more than {_MAX_DEPTH} tables deep; no case field is")
    out: List[Tuple[str, Any]] = []
    for key, v in values.items():
        if not isinstance(key, str):
            raise TypeError(f"with_values: a path must be a str, got {type(key).__name__} {key!r}")
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(v, Mapping) and v:
            out.extend(_dotted(path, v, depth + 1))
        else:
            out.append((path, _plain(path, v)))
    return out


def _native_case(function: str, case: Any) -> Any:
    """The native case of ``case``, which must be a :class:`Case`; a path
    in its place is a TypeError that says how to make one."""
    if isinstance(case, Case):
        return case._native
    if isinstance(case, (str, os.PathLike)):
        raise TypeError(f"{function}: case must be a Case, got the path {os.fspath(case)!r}: use Case.load(path)")
    raise TypeError(f"{function}: case must be a Case, got {type(case).__name__}")


def _columns(d: Dict[str, Any]) -> Dict[str, np.ndarray]:
    """Text columns (lists of str) as object arrays; numbers as they are."""
    return {k: (v if isinstance(v, np.ndarray) else np.asarray(v, dtype=object)) for k, v in d.items()}


def _times(function: str, t_s: Any, error: type, from_zero: bool) -> np.ndarray:
    """``t_s`` as float64 times, each finite (and >= 0 with ``from_zero``),
    else ``error`` naming the first that is not."""
    t = _floats("t_s", t_s, error)
    bad = ~np.isfinite(t)
    if from_zero:
        bad |= ~(t >= 0.0)
    if bad.any():
        k = int(np.flatnonzero(bad.ravel())[0])
        rule = "finite and >= 0 (the motion starts at 0)" if from_zero else "finite"
        raise error(f"{function}: t_s must be {rule}, got {t.ravel()[k]!r} at index {k}")
    return t


def _frame(columns: Mapping[str, np.ndarray], what: str) -> Any:
    """``columns`` as a pandas DataFrame indexed by ``t_s``."""
    try:
        import pandas as pd
    except ImportError as e:  # pragma: no cover - depends on the environment
        raise ImportError(f"{what}.to_pandas needs pandas: pip install pandas") from e
    frame = pd.DataFrame({k: v for k, v in columns.items()})
    return frame.set_index("t_s") if "t_s" in frame.columns else frame


def _number(v: Any) -> str:
    """A number as a table shows it: 6 significant digits; None as n/a."""
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)


def _html(title: str, rows: List[Tuple[str, Any]]) -> str:
    """A small two-column table (what Jupyter shows of a result)."""
    cells = "".join(
        f"<tr><th style='text-align:left'>{html.escape(k)}</th><td style='text-align:left'>{html.escape(_number(v))}</td></tr>"
        for k, v in rows
    )
    return f"<table><caption style='text-align:left'><b>{html.escape(title)}</b></caption>{cells}</table>"


def _get(d: Any, *keys: Any) -> Any:
    """``d[k0][k1]...``, or None where a key is missing."""
    for k in keys:
        try:
            d = d[k]
        except (KeyError, IndexError, TypeError):
            return None
    return d


class Case:
    """A case, validated by the rules the command line applies, with the same
    messages. Build one with :meth:`load`, :meth:`from_toml` or
    :meth:`from_dict`, or take a bundled one, ``tc.cases.load(name)``; it
    cannot be changed, but :meth:`with_values` gives a new case with values
    set by the sweeps' dotted paths."""

    __slots__ = ("_native",)

    def __init__(self, native: Any) -> None:
        self._native = native

    @staticmethod
    def load(path: PathLike) -> "Case":
        """The case file ``path`` (a deck file it names is relative to it)."""
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"Case.load: path must be a str or path, got {type(path).__name__}")
        return Case(_native.case_load(os.fspath(path)))

    @staticmethod
    def from_toml(text: str, folder: Optional[PathLike] = None) -> "Case":
        """Case text; a deck file it names is relative to ``folder`` (default:
        the current folder)."""
        if not isinstance(text, str):
            raise TypeError(f"Case.from_toml: text must be a str, got {type(text).__name__}")
        return Case(_native.case_from_toml(text, None if folder is None else os.fspath(folder)))

    @staticmethod
    def from_dict(d: Mapping[str, Any], folder: Optional[PathLike] = None) -> "Case":
        """A case from a dict with the case file's tables and keys (NumPy
        numbers and arrays are taken as Python's)."""
        if not isinstance(d, Mapping):
            raise TypeError(f"Case.from_dict: d must be a mapping of the case file's tables, got {type(d).__name__}")
        return Case(_native.case_from_dict(_plain("the case", d), None if folder is None else os.fspath(folder)))

    @property
    def name(self) -> str:
        """The case's name."""
        return self._native.name

    def to_dict(self) -> Dict[str, Any]:
        """The case as a dict, every default filled in and any deck inline."""
        return json.loads(self._native.to_json())

    def to_toml(self) -> str:
        """The case as TOML text, which :meth:`from_toml` reads back."""
        return self._native.to_toml()

    def with_values(self, values: Mapping[str, Any]) -> "Case":
        """A new case with values set, validated: by dotted paths,
        ``{"initial.alpha_deg": 5.0}``, or by nested dicts, which merge into
        the case's tables (``{"aero": {"cm_alpha": -20.0}}`` sets Cm_alpha
        and keeps every other aero value). NumPy numbers and arrays are taken
        as Python's. A deck file, ``{"aero.deck.file": "decks/b.csv"}``, is
        read as the case file would read it, relative to the case's own
        folder: its file's for :meth:`load` (and a bundled case), the
        ``folder`` given to :meth:`from_toml` or :meth:`from_dict`, else the
        current folder when the case was made (each taken as an absolute
        folder then, so that a later ``os.chdir`` changes nothing; the new
        case keeps it); its grid and columns replace
        the case's deck (its ``scale`` and ``add`` stay), and a cell set
        beside it (``aero.deck.cm[0][10]``) changes that file's deck."""
        if not isinstance(values, Mapping):
            raise TypeError(f"with_values: values must be a mapping of dotted paths, got {type(values).__name__}")
        return Case(self._native.with_values(_dotted("", values)))

    def __repr__(self) -> str:
        return f"Case({self.name!r})"

    def _repr_html_(self) -> str:
        d = self.to_dict()
        rows = [

                ("description", d.get("description") or ""),
                ("units", d.get("units")),
                ("mass", _get(d, "vehicle", "mass")),
                ("Ix, I", f"{_number(_get(d, 'vehicle', 'ix'))}, {_number(_get(d, 'vehicle', 'i'))}"),
                ("Cm_alpha", _get(d, "aero", "cm_alpha")),
                ("alpha0, beta0 (deg)", f"{_number(_get(d, 'initial', 'alpha_deg'))}, {_number(_get(d, 'initial', 'beta_deg'))}"),
                ("spin p (rad/s)", _get(d, "flight", "spin_rad_s")),
                ("speed", _get(d, "flight", "speed")),
                ("t_end (s)", _get(d, "run", "t_end_s")),
        ]
        # What the case leaves out (a mass, where no force acts) is not shown.
        return _html(f"Case {self.name}", [(k, v) for k, v in rows if v is not None])


class Theory:
    """The closed-form solution of a case: :attr:`report` is the dict that
    ``theory --json`` prints, :attr:`history` the columns of ``theory --csv``
    on the case's grid, and :meth:`xi` evaluates the motion at any times."""

    def __init__(self, case: Case, model: str, method: str) -> None:
        self._case, self.model, self.method = case, model, _method("theory", method)
        report, history = _native.theory(_native_case("theory", case), model, self.method)
        self.report: Dict[str, Any] = report
        self.history: Dict[str, np.ndarray] = _columns(history)

    def __repr__(self) -> str:
        return f"Theory({self._case.name!r}, model={self.model!r}, method={self.method!r})"

    def _repr_html_(self) -> str:
        r = self.report
        modes = _get(r, "stability", "modes") or []
        rows: List[Tuple[str, Any]] = [("motion", " ".join(str(v) for v in (_get(r, "classification") or {}).values()))]
        for k, label in ((0, "nutation"), (1, "precession")):
            rows.append((f"{label}: lambda (1/s), w (rad/s)", f"{_number(_get(modes, k, 'lambda_per_s'))}, {_number(_get(modes, k, 'omega_rad_s'))}"))
        for arm in ("K1", "K2", "K3"):
            rows.append((f"|{arm}| (deg)", _get(r, "arms", arm, "magnitude_deg")))
        rows += [("S_g", _get(r, "s_g")), ("tau", _get(r, "tau"))]
        return _html(f"Theory of {self._case.name} ({self.model}, {self.method})", rows)

    def xi(self, t_s: Any) -> np.ndarray:
        """xi = beta + i alpha (rad) at the times ``t_s`` (s): the closed form
        at any times for ``vaughn1968``; for ``extended``, times on one uniform
        grid from 0. A negative or non-finite time is a ``ValueError``
        (:class:`CaseError`)."""
        t = _times("Theory.xi", t_s, CaseError, from_zero=True)
        return _native.theory_at(self._case._native, self.model, self.method, t.ravel()).reshape(t.shape)

    def alpha_deg(self, t_s: Any) -> np.ndarray:
        """alpha (deg) at the times ``t_s``."""
        return np.degrees(self.xi(t_s).imag)

    def beta_deg(self, t_s: Any) -> np.ndarray:
        """beta (deg) at the times ``t_s``."""
        return np.degrees(self.xi(t_s).real)

    def to_pandas(self) -> Any:
        """:attr:`history` as a pandas DataFrame indexed by ``t_s``."""
        return _frame(self.history, "Theory")


def theory(case: Case, model: str = "vaughn1968", method: str = "exact") -> Theory:
    """The theory of ``case`` by ``model`` (``vaughn1968`` or ``extended``) and
    ``method`` (``exact``, ``vaughn-full``, ``vaughn-simplified``,
    ``epicyclic``; ``_`` for ``-`` too), as ``theory --json``."""
    return Theory(case, model, method)


class SixdofRun(dict):
    """A 6-DOF run: a dict of the columns of ``sixdof --csv`` (NumPy
    arrays, so ``pd.DataFrame(run)`` is its frame), with :attr:`report`, the
    dict of ``sixdof --json`` (method, tolerances, step statistics, final
    state), apart from them."""

    def __init__(self, case: Case, report: Dict[str, Any], history: Dict[str, np.ndarray]) -> None:
        super().__init__(history)
        self._case = case
        self.report = report

    @property
    def history(self) -> Dict[str, np.ndarray]:
        """The columns (the run itself), as :class:`Theory` and
        :class:`Comparison` name theirs."""
        return self

    def __repr__(self) -> str:
        n = len(self.history.get("t_s", ()))
        return f"SixdofRun({self._case.name!r}: {n} samples, columns {list(self.history)})"

    def _repr_html_(self) -> str:
        r = self.report
        return _html(
            f"6-DOF run of {self._case.name}",
            [
                ("samples", len(self.history.get("t_s", ()))),
                ("method", _get(r, "method")),
                ("accepted, rejected steps", f"{_number(_get(r, 'accepted_steps'))}, {_number(_get(r, 'rejected_steps'))}"),
                ("max total angle (deg)", float(np.nanmax(self.history["total_angle_deg"])) if "total_angle_deg" in self.history else None),
            ],
        )

    def to_pandas(self) -> Any:
        """The columns as a pandas DataFrame indexed by ``t_s``."""
        return _frame(self.history, "SixdofRun")


def sixdof(case: Case) -> SixdofRun:
    """The 6-DOF run of ``case`` on its grid: the columns of ``sixdof
    --csv``, their names carrying their units (``speed_fps`` or
    ``speed_mps`` by the case's units), and :attr:`SixdofRun.report`."""
    report, history = _native.sixdof(_native_case("sixdof", case))
    return SixdofRun(case, report, _columns(history))


class Comparison:
    """A case's theory against its 6-DOF, as ``run`` writes it: :attr:`summary`
    is the dict of summary.json, :attr:`history` the columns of history.csv."""

    def __init__(self, summary: Dict[str, Any], history: Dict[str, np.ndarray]) -> None:
        self.summary = summary
        self.history = history

    def __repr__(self) -> str:
        v = self.summary.get("verdict") or {}
        return f"Comparison({self.summary.get('case')!r}: the report's theory {v.get('words', 'n/a')})"

    def _repr_html_(self) -> str:
        s = self.summary
        v = s.get("verdict") or {}
        rows: List[Tuple[str, Any]] = [
            ("the report's theory", v.get("words")),
            ("the extended theory", "holds" if v.get("extended_holds") else "does not hold"),
            ("agreement (% of the peak)", v.get("agreement_percent")),
        ]
        for method, e in (s.get("error_by_method") or {}).items():
            rows.append((f"rel_max, {method}", _get(e, "rel_max")))
        rows.append(("rel_max, extended", _get(s, "error_extended", "rel_max")))
        check = s.get("check") or {}
        if check:
            rows.append(("regression check", "within limits" if check.get("pass") else "outside limits"))
        return _html(f"Comparison of {s.get('case')}", rows)

    def to_pandas(self) -> Any:
        """The history as a pandas DataFrame indexed by ``t_s`` (pandas must
        be installed)."""
        return _frame(self.history, "Comparison")


def compare(case: Case, method: str = "exact") -> Comparison:
    """The comparison ``run`` makes of ``case`` (every method, the extended
    theory, the error budget, the fit of the 6-DOF's history); ``method`` is
    the one reported first, as ``run --method``."""
    summary, history = _native.compare(_native_case("compare", case), _method("compare", method))
    return Comparison(summary, _columns(history))


class Fit:
    """A tricyclic motion fitted to a history: :attr:`report` is the dict of
    ``fit --json`` (``fit[key]`` is ``fit.report[key]``), :attr:`history`
    the fitted angles at the data's times (``t_s``, ``alpha_deg``,
    ``beta_deg``), and :meth:`xi`, :meth:`alpha_deg`, :meth:`beta_deg` the
    fitted motion at any times, as :class:`Theory` has them."""

    def __init__(self, case: Case, report: Dict[str, Any], native: Any, t_s: np.ndarray) -> None:
        self._case, self._native = case, native
        self.report = report
        xi = native.xi(t_s)
        self.history: Dict[str, np.ndarray] = {
            "t_s": t_s,
            "alpha_deg": np.degrees(xi.imag),
            "beta_deg": np.degrees(xi.real),
        }

    def __getitem__(self, key: str) -> Any:
        return self.report[key]

    @property
    def coefficients(self) -> Dict[str, Any]:
        """The coefficients the fitted motion implies, each with its value,
        standard error and the case's value."""
        return self.report["coefficients"]

    def xi(self, t_s: Any) -> np.ndarray:
        """xi = beta + i alpha (rad) of the fitted motion at the times ``t_s``
        (s, finite: a ``ValueError``, :class:`FitError`, else)."""
        t = _times("Fit.xi", t_s, FitError, from_zero=False)
        return self._native.xi(t.ravel()).reshape(t.shape)

    def alpha_deg(self, t_s: Any) -> np.ndarray:
        """The fitted alpha (deg) at the times ``t_s``."""
        return np.degrees(self.xi(t_s).imag)

    def beta_deg(self, t_s: Any) -> np.ndarray:
        """The fitted beta (deg) at the times ``t_s``."""
        return np.degrees(self.xi(t_s).real)

    def to_pandas(self) -> Any:
        """:attr:`history` as a pandas DataFrame indexed by ``t_s``."""
        return _frame(self.history, "Fit")

    def __repr__(self) -> str:
        cm = _get(self.report, "coefficients", "cm_alpha", "value")
        return f"Fit({self._case.name!r}: {self.report.get('points')} points, Cm_alpha {_number(cm)}, residual {_number(self.report.get('residual_rms_deg'))} deg rms)"

    def _repr_html_(self) -> str:
        rows: List[Tuple[str, Any]] = [
            ("points", self.report.get("points")),
            ("residual rms (deg)", self.report.get("residual_rms_deg")),
        ]
        for name, c in (self.report.get("coefficients") or {}).items():
            if c:
                rows.append((name, f"{_number(c.get('value'))} ± {_number(c.get('se'))} (case {_number(c.get('case'))})"))
        for w in self.report.get("warnings") or []:
            rows.append(("warning", w))
        return _html(f"Fit of {self._case.name}", rows)


def fit(
    case: Case,
    t_s: Any,
    alpha_deg: Any,
    beta_deg: Any,
    *,
    model: str = "vaughn1968",
    trim: bool = True,
    repose: bool = True,
    fit_spin: bool = False,
) -> Fit:
    """The tricyclic motion fitted to a history (times in s, angles in deg,
    NaN for a missing angle), as ``fit --json``; ``trim=False`` and
    ``repose=False`` are ``--no-trim`` and ``--no-repose``. A fit that fails
    its own checks (the gyroscopic check; a residual far above the data's
    noise, as a limit cycle gives) raises :class:`FitError` with the
    reason, the report as its ``report``, as ``fit`` exits 1."""
    names = ("t_s", "alpha_deg", "beta_deg")
    arrays = [_floats(n, x, FitError).ravel() for n, x in zip(names, (t_s, alpha_deg, beta_deg))]
    report, native = _native.fit(_native_case("fit", case), *arrays, model, trim, repose, fit_spin)
    if not report.get("ok", True):
        # As `fit` exits 1: a fit that fails its own checks is no answer;
        # the report (what went wrong, in numbers) rides on the error.
        error = FitError(f"the fit failed: {report.get('failure')}")
        error.report = report
        raise error
    return Fit(case, report, native, arrays[0])


def _sweep_table(spec: Mapping[str, Any]) -> Tuple[Dict[str, Any], Any]:
    """A sweep dict as the native side takes it: the table with plain
    values, and its base case when the base is a :class:`Case` (a path
    stays in the table, relative to the current folder)."""
    table = dict(spec)
    base = table.pop("base", None)
    native_base = None
    if isinstance(base, Case):
        native_base = base._native
    elif isinstance(base, (str, os.PathLike)):
        table["base"] = os.fspath(base)
    elif base is not None:
        raise TypeError(f"sweep: base must be a Case or a case file's path, got {type(base).__name__}")
    for key in table:
        if not isinstance(key, str):
            raise TypeError(f"sweep: a key must be a str, got {type(key).__name__} {key!r}")
    try:
        return _plain("sweep", table), native_base
    except CaseError as e:
        raise SweepError(str(e)) from None


def sweep(
    spec: Union[PathLike, Mapping[str, Any]],
    threads: Optional[int] = None,
    progress: bool = False,
    out: Optional[PathLike] = None,
    resume: bool = False,
) -> Dict[str, np.ndarray]:
    """A parameter sweep, as ``sweep``: ``spec`` is a sweep file or a dict of
    one, whose ``base`` is a :class:`Case` or a case file's path (relative
    to the current folder) and whose axes' values may be NumPy arrays; the
    result is the columns of points.csv. ``out`` keeps the sweep's folder
    (points.csv, sweep.json, figures, page) there; Ctrl-C stops the sweep
    between points, raising ``KeyboardInterrupt``, and ``resume=True`` into
    the same ``out`` then runs only the points not yet done, as
    ``--resume``. A failed point is a row with ``status`` ``failed`` and its
    ``message``; a sweep whose every point failed has no result and raises
    :class:`SweepError` with the command line's message (which names the
    first point's reason), as ``sweep`` exits 1. A deck file an axis names
    (``aero.deck.file``) is read relative to the base case's folder (a
    :class:`Case`'s own, as :meth:`Case.with_values` reads it)."""
    out_s = None if out is None else os.fspath(out)
    threads = _threads(threads)
    if resume and out_s is None:
        raise TypeError("sweep: resume=True needs out, the folder of the sweep to resume")
    if isinstance(spec, Mapping):
        table, base = _sweep_table(spec)
        cols = _native.sweep(None, table, base, out_s, threads, bool(progress), bool(resume))
    elif isinstance(spec, (str, os.PathLike)):
        cols = _native.sweep(os.fspath(spec), None, None, out_s, threads, bool(progress), bool(resume))
    else:
        raise TypeError(f"sweep: spec must be a sweep file's path or a dict of one, got {type(spec).__name__}")
    return _columns(cols)


class Identification:
    """Coefficients identified from flights: :attr:`report` is the dict of
    ``identify --json`` (``result[key]`` is ``result.report[key]``)."""

    def __init__(self, report: Dict[str, Any]) -> None:
        self.report = report

    def __getitem__(self, key: str) -> Any:
        return self.report[key]

    @property
    def converged(self) -> bool:
        """Whether the fit converged (else the report is its last iterate)."""
        return bool(self.report.get("converged"))

    @property
    def coefficients(self) -> Dict[str, Tuple[float, Optional[float]]]:
        """Each identified coefficient's path: (value, standard error)."""
        return {c["path"]: (c["value"], c.get("se")) for c in self.report.get("coefficients") or []}

    def __repr__(self) -> str:
        state = "converged" if self.converged else "did not converge"
        parts = ", ".join(f"{p} = {_number(v)}" for p, (v, _) in self.coefficients.items())
        return f"Identification({self.report.get('name')!r}, {state}: {parts})"

    def _repr_html_(self) -> str:
        rows: List[Tuple[str, Any]] = [
            ("converged", self.converged),
            ("stop", self.report.get("stop_reason")),
            ("residual rms (deg)", self.report.get("residual_rms_deg")),
        ]
        for p, (v, se) in self.coefficients.items():
            rows.append((p, f"{_number(v)} ± {_number(se)}"))
        for w in self.report.get("warnings") or []:
            rows.append(("warning", w))
        return _html(f"Identification {self.report.get('name')}", rows)


def identify(fit_file: PathLike, max_iterations: int = 50) -> Identification:
    """Identification from flights, as ``identify --json``: the 6-DOF fitted to
    every flight of ``fit_file`` at once. A fit that does not converge is
    returned with ``converged`` false, as the command reports its last
    iterate. Ctrl-C stops it before its next 6-DOF run
    (``KeyboardInterrupt``)."""
    if not isinstance(fit_file, (str, os.PathLike)):
        raise TypeError(f"identify: fit_file must be a path, got {type(fit_file).__name__}")
    if isinstance(max_iterations, (bool, np.bool_)) or not isinstance(max_iterations, (int, np.integer)):
        raise TypeError(f"identify: max_iterations must be an int, got {type(max_iterations).__name__}")
    if not 1 <= int(max_iterations) <= 10_000:
        raise IdentifyError(f"--max-iterations must be between 1 and 10000, got {int(max_iterations)}")
    report, _converged = _native.identify(os.fspath(fit_file), int(max_iterations))
    return Identification(report)


from . import cases  # noqa: E402  (it uses Case, defined above)

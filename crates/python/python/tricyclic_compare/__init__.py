"""tricyclic_compare: the closed-form tricyclic theory of a rolling missile's
angular motion (H. R. Vaughn, Sandia SC-M-67-2933, 1968) against a nonlinear
6-DOF, from Python.

Every function gives what the ``tricyclic-compare`` command gives on the same
inputs, to the bit: the reports are the dicts of the command's JSON, the
histories the columns of its CSV files as NumPy arrays (an empty cell is NaN).
Long work runs outside the interpreter lock and on all cores.

>>> import tricyclic_compare as tc
>>> case = tc.Case.load("cases/vaughn1968_tricyclic_3s.toml")
>>> result = tc.compare(case)
>>> result.summary["error"]["rel_max"]      # doctest: +SKIP
0.0064...

Errors raise :class:`CaseError`, :class:`FitError`, :class:`SweepError` or
:class:`IdentifyError`, all :class:`TricyclicError` and so ``ValueError``,
with the command line's message.
"""

from __future__ import annotations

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
    "FitError",
    "IdentifyError",
    "SweepError",
    "Theory",
    "TricyclicError",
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

__all__ = [
    "Case",
    "Theory",
    "Comparison",
    "theory",
    "sixdof",
    "compare",
    "fit",
    "sweep",
    "identify",
    "TricyclicError",
    "CaseError",
    "FitError",
    "SweepError",
    "IdentifyError",
]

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


def _plain(at: str, v: Any) -> Any:
    """``v`` with NumPy's numbers and arrays as Python's (a 0-d array as its
    number), tuples as lists, recursively; anything else as it is, for the
    native side to judge."""
    if isinstance(v, np.ndarray):
        v = v.tolist()
    elif isinstance(v, np.generic):
        v = v.item()
    if isinstance(v, Mapping):
        return {k: _plain(f"{at}.{k}", x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(f"{at}[{i}]", x) for i, x in enumerate(v)]
    return v


def _dotted(prefix: str, values: Mapping[str, Any]) -> List[Tuple[str, Any]]:
    """``values`` as (dotted path, plain value) pairs: a nested dict's leaves
    each at its own path, so that it merges into the case's table."""
    out: List[Tuple[str, Any]] = []
    for key, v in values.items():
        if not isinstance(key, str):
            raise TypeError(f"with_values: a path must be a str, got {type(key).__name__} {key!r}")
        path = f"{prefix}.{key}" if prefix else key
        if isinstance(v, Mapping) and v:
            out.extend(_dotted(path, v))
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


class Case:
    """A case, validated by the rules the command line applies, with the same
    messages. Build one with :meth:`load`, :meth:`from_toml` or
    :meth:`from_dict`; it cannot be changed, but :meth:`with_values` gives a
    new case with values set by the sweeps' dotted paths."""

    __slots__ = ("_native",)

    def __init__(self, native: Any) -> None:
        self._native = native

    @staticmethod
    def load(path: PathLike) -> "Case":
        """The case file ``path`` (a deck file it names is relative to it)."""
        return Case(_native.case_load(os.fspath(path)))

    @staticmethod
    def from_toml(text: str, folder: Optional[PathLike] = None) -> "Case":
        """Case text; a deck file it names is relative to ``folder`` (default:
        the current folder)."""
        return Case(_native.case_from_toml(text, None if folder is None else os.fspath(folder)))

    @staticmethod
    def from_dict(d: Mapping[str, Any], folder: Optional[PathLike] = None) -> "Case":
        """A case from a dict with the case file's tables and keys (NumPy
        numbers and arrays are taken as Python's)."""
        if not isinstance(d, Mapping):
            raise TypeError(f"from_dict: d must be a mapping of the case file's tables, got {type(d).__name__}")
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
        as Python's."""
        if not isinstance(values, Mapping):
            raise TypeError(f"with_values: values must be a mapping of dotted paths, got {type(values).__name__}")
        return Case(self._native.with_values(_dotted("", values)))

    def __repr__(self) -> str:
        return f"Case({self.name!r})"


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

    def xi(self, t_s: Any) -> np.ndarray:
        """xi = beta + i alpha (rad) at the times ``t_s`` (s): the closed form
        at any times for ``vaughn1968``; for ``extended``, times on one uniform
        grid from 0."""
        t = _floats("t_s", t_s, CaseError)
        bad = ~(np.isfinite(t) & (t >= 0.0))
        if bad.any():
            k = int(np.flatnonzero(bad.ravel())[0])
            raise CaseError(f"t_s must be finite and >= 0 (the motion starts at 0), got {t.ravel()[k]!r} at index {k}")
        return _native.theory_at(self._case._native, self.model, self.method, t.ravel()).reshape(t.shape)

    def alpha_deg(self, t_s: Any) -> np.ndarray:
        """alpha (deg) at the times ``t_s``."""
        return np.degrees(self.xi(t_s).imag)

    def beta_deg(self, t_s: Any) -> np.ndarray:
        """beta (deg) at the times ``t_s``."""
        return np.degrees(self.xi(t_s).real)


def theory(case: Case, model: str = "vaughn1968", method: str = "exact") -> Theory:
    """The theory of ``case`` by ``model`` (``vaughn1968`` or ``extended``) and
    ``method`` (``exact``, ``vaughn-full``, ``vaughn-simplified``,
    ``epicyclic``), as ``theory --json``."""
    return Theory(case, model, method)


def sixdof(case: Case) -> Dict[str, Any]:
    """The 6-DOF run of ``case`` on its grid: the columns of ``sixdof --csv``
    as arrays, and under ``"report"`` the dict of ``sixdof --json`` (method,
    tolerances, step statistics, final state)."""
    report, history = _native.sixdof(_native_case("sixdof", case))
    out: Dict[str, Any] = _columns(history)
    out["report"] = report
    return out


class Comparison:
    """A case's theory against its 6-DOF, as ``run`` writes it: :attr:`summary`
    is the dict of summary.json, :attr:`history` the columns of history.csv."""

    def __init__(self, summary: Dict[str, Any], history: Dict[str, np.ndarray]) -> None:
        self.summary = summary
        self.history = history

    def __repr__(self) -> str:
        v = self.summary.get("verdict") or {}
        return f"Comparison({self.summary.get('case')!r}: the report's theory {v.get('words', 'n/a')})"

    def to_pandas(self) -> Any:
        """The history as a pandas DataFrame (pandas must be installed)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Comparison.to_pandas needs pandas: pip install pandas") from e
        return pd.DataFrame(self.history)


def compare(case: Case, method: str = "exact") -> Comparison:
    """The comparison ``run`` makes of ``case`` (every method, the extended
    theory, the error budget, the fit of the 6-DOF's history); ``method`` is
    the one reported first, as ``run --method``."""
    summary, history = _native.compare(_native_case("compare", case), _method("compare", method))
    return Comparison(summary, _columns(history))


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
) -> Dict[str, Any]:
    """The tricyclic motion fitted to a history (times in s, angles in deg,
    NaN for a missing angle), as ``fit --json``; ``trim=False`` and
    ``repose=False`` are ``--no-trim`` and ``--no-repose``."""
    names = ("t_s", "alpha_deg", "beta_deg")
    arrays = [_floats(n, x, FitError).ravel() for n, x in zip(names, (t_s, alpha_deg, beta_deg))]
    return _native.fit(_native_case("fit", case), *arrays, model, trim, repose, fit_spin)


def sweep(
    spec: Union[PathLike, Mapping[str, Any]],
    threads: Optional[int] = None,
    progress: bool = False,
    out: Optional[PathLike] = None,
) -> Dict[str, np.ndarray]:
    """A parameter sweep, as ``sweep``: ``spec`` is a sweep file or a dict of
    one (its ``base`` relative to the current folder); the result is the
    columns of points.csv. ``out`` also keeps the sweep's folder (points.csv,
    sweep.json, figures) there."""
    out_s = None if out is None else os.fspath(out)
    threads = _threads(threads)
    if isinstance(spec, Mapping):
        # NumPy values (np.linspace(...) as an axis's values) as Python's.
        text = _native.json_to_toml(json.dumps(_plain("the sweep", dict(spec))))
        cols = _native.sweep(None, text, out_s, threads, progress)
    else:
        cols = _native.sweep(os.fspath(spec), None, out_s, threads, progress)
    return _columns(cols)


def identify(fit_file: PathLike, max_iterations: int = 50) -> Dict[str, Any]:
    """Identification from flights, as ``identify --json``: the 6-DOF fitted to
    every flight of ``fit_file`` at once. A fit that does not converge is
    returned with ``converged`` false, as the command reports its last
    iterate."""
    report, _converged = _native.identify(os.fspath(fit_file), max_iterations)
    return report

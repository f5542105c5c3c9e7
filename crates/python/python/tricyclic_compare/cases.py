"""The cases bundled with the package: the repository's ``cases/`` folder
(the report's Table I cases and the others the command line is checked on,
their decks, the report's Appendix A tables and fit file, and the synthetic
range data of ``range/``), so that examples run wherever the package is
installed.

>>> import tricyclic_compare as tc
>>> tc.cases.names()[:2]
['alpha_table_cubic', 'cubic_static_moment']
>>> case = tc.cases.load("vaughn1968_tricyclic")
>>> case.name
'vaughn1968-tricyclic'

A case or fit file that names other files (a deck, histories) finds them
as in the repository: the folder is written once per package version under
the system's temporary folder (:func:`folder`).
"""

from __future__ import annotations

from pathlib import Path
from typing import List

from . import _native

__all__ = ["folder", "load", "names", "path"]


def __dir__() -> List[str]:
    return sorted(__all__)


def folder() -> Path:
    """The bundled ``cases/`` folder on disk (read it, do not write to it)."""
    return Path(_native.bundled_folder())


def names() -> List[str]:
    """The bundled case files at the folder's top, by the name :func:`load`
    takes (the file's name without ``.toml``), in order."""
    return sorted(n[: -len(".toml")] for n in _native.bundled_names() if "/" not in n and n.endswith(".toml"))


def path(name: str) -> Path:
    """The bundled file ``name``: a case's name as :func:`names` gives it
    (``"vaughn1968_tricyclic"``; its ``-`` spelling,
    ``"vaughn1968-tricyclic"``, too), or any file's path under ``cases/``
    (``"range/shell_fit.toml"``, ``"reference/vaughn1968_appendix_a_6dof.csv"``),
    e.g. for :func:`tricyclic_compare.identify`."""
    from . import CaseError

    if not isinstance(name, str):
        raise TypeError(f"cases.path: name must be a str, got {type(name).__name__}")
    files = set(_native.bundled_names())
    for candidate in (name, f"{name}.toml", f"{name.replace('-', '_')}.toml"):
        if candidate in files:
            return folder() / candidate
    raise CaseError(f"no bundled case or file {name!r}; tricyclic_compare.cases.names() lists the cases: {', '.join(names())}")


def load(name: str) -> "Case":  # noqa: F821 (Case is the package's)
    """The bundled case ``name`` (see :func:`path`) as a :class:`Case`."""
    from . import Case

    return Case.load(path(name))

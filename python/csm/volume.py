"""VolumeElement.drive: a path given as an array of F or as columns of F and stress targets,
turned into csm ve's PATH.csv text (read by micro/PathFiles, as csm ve reads its file) and
driven by comm/app/VeDriver; the rows come back as csm ve's ve.csv, a numpy structured array.
"""
import os

import numpy as np

from ._csm import RunError, VolumeElement

# ve.csv's columns (DESIGN.md, csm ve) and their types.
VE_COLUMNS = (("step", "i8"), ("F11", "f8"), ("F12", "f8"), ("F21", "f8"), ("F22", "f8"),
              ("s11", "f8"), ("s12", "f8"), ("s21", "f8"), ("s22", "f8"),
              ("void_ratio", "f8"), ("coordination", "f8"), ("cohesive_coordination", "f8"),
              ("broken_bonds", "i8"), ("dem_steps", "i8"), ("converged", "i8"))
COMPONENTS = ("11", "12", "21", "22")


def _columns(path):
    """(header names, rows of four numbers) of a path given as an array or a dict."""
    if isinstance(path, dict):
        names = []
        for c in COMPONENTS:
            given = [k for k in (f"F{c}", f"s{c}") if k in path]
            if len(given) != 1:
                raise ValueError(f"path: give exactly one of F{c} and s{c} (got {given or 'none'})")
            names.append(given[0])
        unknown = set(path) - set(names)
        if unknown:
            raise ValueError(f"path: unknown column(s) {sorted(unknown)}; columns are Fij or sij")
        columns = np.broadcast_arrays(*[np.atleast_1d(np.asarray(path[n], float)) for n in names])
        return names, np.column_stack(columns)
    F = np.asarray(path, float)
    if F.ndim != 3 or F.shape[1:] != (2, 2):
        raise ValueError(f"path: expected an array of F of shape (n, 2, 2), got {F.shape}")
    return [f"F{c}" for c in COMPONENTS], F.reshape(len(F), 4)


def path_text(path):
    """The PATH.csv text of csm ve for `path`: an array of F, shape (n, 2, 2), or a dict of
    columns F11|s11, F12|s12, F21|s21, F22|s22 (scalars broadcast; s in Pa, tension positive)."""
    names, rows = _columns(path)
    lines = [",".join(names)] + [",".join(repr(float(x)) for x in row) for row in rows]
    return "\n".join(lines) + "\n"


def drive(self, path, tangent=False):
    """Drives the VE along `path` (an array of F, a dict of columns, or a PATH.csv file name) as
    csm ve does, and returns ve.csv's rows as a structured array (VE_COLUMNS; with tangent, a
    field A of shape (2, 2, 2, 2) per row: A[i, j, k, l] = dP_ij/dF_kl). The VE then stands at
    the path's end, committed. A row that does not converge raises RunError, whose .rows holds
    the rows driven (the last one failed), and leaves the VE as it was."""
    if isinstance(path, (str, os.PathLike)):
        with open(path, encoding="utf-8") as stream:
            text, source = stream.read(), os.fspath(path)
    else:
        text, source = path_text(path), "path"
    table, tangents, failure = self._drive(text, source, tangent)
    dtype = list(VE_COLUMNS) + ([("A", "f8", (2, 2, 2, 2))] if tangent else [])
    rows = np.zeros(len(table), dtype=dtype)
    for k, (name, _) in enumerate(VE_COLUMNS):
        rows[name] = table[:, k]
    if tangent:
        rows["A"] = tangents
    if failure is not None:
        error = RunError(f"row {len(rows)} of {source} did not converge: {failure}")
        error.rows = rows
        raise error
    return rows


VolumeElement.drive = drive

"""VE states in HDF5 (checkpoints, `csm prepare` output) through one adapter: read_ve_state.

The layout is the flat-table one of micro/FlatState.hpp as comm/ stores it (checkpoint:
/points/<table>/<column> with per-gp <table>/row_offset and row_count). Expected, under a
group G (the first of CANDIDATE_GROUPS that holds a `grain` table, or one named by the caller):

  G/ve/H11 H12 H21 H22        per VE: cell matrix (m), columns are the cell vectors
  G/grain/radius (or r)       per grain, all VEs concatenated
  G/grain/x, y                current positions (m), or reduced coordinates sx, sy (or s1, s2;
                              x = H s)
  G/contact/i, j              per contact: grain indices local to the contact's VE
  G/contact/bonded            1 for an intact bond, 0 otherwise
  G/contact/fn                optional normal force (N/m), compression positive; without it the
                              force chains are drawn from the overlap r_i + r_j - d (= fn/kn)
  G/contact/broken            optional: 1 where a bond has broken
  offsets of each VE's rows:  G/<table>/row_offset and row_count (one entry per VE), or
                              G/<table>_offset or G/<table>/offset (n_ve + 1 entries); none is
                              needed when G holds one VE only

Anything missing is reported in one message listing every missing name.
"""
from dataclasses import dataclass

import h5py
import numpy as np

CANDIDATE_GROUPS = ("/points", "/", "/ve_states", "/states", "/micro", "/ve")
CELL_COLUMNS = ("H11", "H12", "H21", "H22")
ALIASES = {"radius": ("radius", "r"), "x": ("x",), "y": ("y",), "s1": ("sx", "s1"),
           "s2": ("sy", "s2")}


class VeLayoutError(ValueError):
    """A file without the datasets that a VE drawing needs."""


@dataclass
class VeState:
    """One VE: its cell, grains (positions, radii) and contacts (pairs, force, bond state)."""
    cell: np.ndarray       # 2 x 2, columns the cell vectors
    positions: np.ndarray  # n x 2 (m)
    radius: np.ndarray     # n
    pairs: np.ndarray      # m x 2 local grain indices
    fn: np.ndarray         # m, compression positive (or the overlap, see force_source)
    bonded: np.ndarray     # m, bool
    broken: np.ndarray     # m, bool
    force_source: str      # "fn" or "overlap"

    def branch_vectors(self):
        """Nearest-image vectors from grain i to grain j of every contact."""
        inverse = np.linalg.inv(self.cell)
        delta = self.positions[self.pairs[:, 1]] - self.positions[self.pairs[:, 0]]
        reduced = delta @ inverse.T
        return (reduced - np.round(reduced)) @ self.cell.T


def _find_group(h5, group):
    if group is not None:
        if group not in h5:
            raise VeLayoutError(f"{h5.filename}: no group {group}")
        return h5[group]
    for name in CANDIDATE_GROUPS:
        if name in h5 and isinstance(h5[name], h5py.Group) and "grain" in h5[name]:
            return h5[name]
    raise VeLayoutError(f"{h5.filename}: no VE tables (a 'grain' group) under any of "
                        f"{', '.join(CANDIDATE_GROUPS)}")


def _column(table, names):
    return next((table[n] for n in names if table is not None and n in table), None)


def _offsets(group, table, rows, missing):
    """(n_ve + 1) first rows of each VE in the table, from whichever form the file uses."""
    columns = group.get(table)
    start, count = _column(columns, ("row_offset",)), _column(columns, ("row_count",))
    if start is not None and count is not None:
        start, count = np.asarray(start[()], np.int64), np.asarray(count[()], np.int64)
        if np.any(start[1:] != start[:-1] + count[:-1]):
            raise VeLayoutError(f"{group.file.filename}: {table}/row_offset and row_count do not "
                                "describe consecutive rows")
        return np.append(start, start[-1] + count[-1]) if start.size else np.zeros(1, np.int64)
    for source in (group.get(f"{table}_offset"), _column(columns, ("offset",))):
        if source is not None:
            return np.asarray(source[()], dtype=np.int64)
    if "ve" in group and len(group["ve"][CELL_COLUMNS[0]]) == 1:
        return np.array([0, rows], dtype=np.int64)
    missing.append(f"{table}_offset")
    return None


def read_ve_state(path, index=0, group=None):
    """The VE number `index` of the file at `path` (see the module docstring for the layout)."""
    with h5py.File(path, "r") as h5:
        g = _find_group(h5, group)
        ve, grain, contact = g.get("ve"), g.get("grain"), g.get("contact")
        missing = [f"ve/{c}" for c in CELL_COLUMNS if _column(ve, (c,)) is None]
        radius = _column(grain, ALIASES["radius"])
        if radius is None:
            missing.append("grain/radius")
        absolute = all(_column(grain, ALIASES[c]) is not None for c in ("x", "y"))
        reduced = all(_column(grain, ALIASES[c]) is not None for c in ("s1", "s2"))
        if not (absolute or reduced):
            missing.append("grain/x,y or grain/sx,sy")
        missing += [f"contact/{c}" for c in ("i", "j", "bonded") if _column(contact, (c,)) is None]
        if missing:
            raise VeLayoutError(f"{path}: VE tables under {g.name} lack {', '.join(missing)}")
        grain_at = _offsets(g, "grain", len(radius), missing)
        contact_at = _offsets(g, "contact", len(contact["i"]), missing)
        if missing:
            raise VeLayoutError(f"{path}: VE tables under {g.name} lack {', '.join(missing)}")
        count = len(grain_at) - 1
        if not 0 <= index < count:
            raise VeLayoutError(f"{path}: VE {index} requested, the file holds {count}")
        cell = np.array([ve[c][index] for c in CELL_COLUMNS], float).reshape(2, 2)
        rows = slice(grain_at[index], grain_at[index + 1])
        crow = slice(contact_at[index], contact_at[index + 1])
        if absolute:
            positions = np.column_stack([grain["x"][rows], grain["y"][rows]])
        else:
            positions = np.column_stack([_column(grain, ALIASES["s1"])[rows],
                                         _column(grain, ALIASES["s2"])[rows]]) @ cell.T
        broken = contact["broken"][crow] if "broken" in contact else np.zeros(crow.stop - crow.start)
        state = VeState(cell=cell, positions=positions, radius=np.asarray(radius[rows], float),
                        pairs=np.column_stack([contact["i"][crow], contact["j"][crow]]).astype(int),
                        fn=np.zeros(crow.stop - crow.start),
                        bonded=np.asarray(contact["bonded"][crow]) != 0,
                        broken=np.asarray(broken) != 0,
                        force_source="fn" if "fn" in contact else "overlap")
        if "fn" in contact:
            state.fn = np.asarray(contact["fn"][crow], float)
        else:
            distance = np.linalg.norm(state.branch_vectors(), axis=1)
            state.fn = state.radius[state.pairs[:, 0]] + state.radius[state.pairs[:, 1]] - distance
        return state

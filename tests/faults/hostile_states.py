"""Well-formed but absurd contents of csm's HDF5 files, for hostile_inputs.py: (label,
mutation, must_refuse) as in hostile_hdf5.py. The VE states of a checkpoint or prepared-VE
file (NaN and Inf, grains overlapping or far outside the cell, a degenerate cell, 10^9 grains
declared, contacts that join no grains, settings out of range), its macro state and scene text,
and the fields of fields.h5."""
import numpy as np

from hostile_hdf5 import declare_huge, rewrite
import hostile_text

NAN, INF = float("nan"), float("inf")


def _edit(f, name, change):
    data = f[name][()]
    change(data)
    rewrite(f, name, data)


def _rows_of_gp0(f, table):
    offset = int(f[f"points/{table}/row_offset"][0])
    return slice(offset, offset + int(f[f"points/{table}/row_count"][0]))


def _set(f, name, value, where=None):
    """Sets dataset `name` (at index `where`, default the rows of gp 0) to `value`."""
    def change(data):
        if where is not None:
            data[where] = value
        else:
            data[...] = value
    _edit(f, name, change)


def _state_values(f, has_macro):
    """(label, dataset, value, index, must_refuse) of the absurd values of one VE state."""
    g0 = _rows_of_gp0(f, "grain")
    rows = []
    for column in ("sx", "sy", "radius", "vx", "ax", "bx", "theta", "omega", "alpha", "beta"):
        for value in (NAN, INF, -INF):
            rows.append((f"grain {column} of gp 0 = {value}", f"points/grain/{column}", value, 0, True))
    rows += [("all grains of gp 0 at one place (overlapping)", "points/grain/sx", 0.5, g0, True),
             ("grain 1 on top of grain 0", "points/grain/sx", None, "copy01", True),
             ("grain 0 a million cells outside the cell", "points/grain/sx", 1.0e6, 0, True),
             ("grain 0 1e300 cells outside the cell", "points/grain/sy", 1.0e300, 0, True),
             ("grain 0 one cell outside (a periodic image)", "points/grain/sx", None, "plus1", False),
             ("grain radius 0", "points/grain/radius", 0.0, 0, True),
             ("grain radius negative", "points/grain/radius", -1.0e-4, 0, True),
             ("grain radius 1 m (overlapping everything)", "points/grain/radius", 1.0, 0, True),
             ("all radii of gp 0 tenfold (overlapping)", "points/grain/radius", None, "times10", True)]
    for column in ("H11", "H12", "H21", "H22", "H0_11", "H0_22", "density", "time"):
        for value in (NAN, INF):
            rows.append((f"ve {column} of gp 0 = {value}", f"points/ve/{column}", value, 0, True))
    rows += [("cell of gp 0 zero", "points/ve/H11", 0.0, 0, True),
             ("cell of gp 0 inverted (det < 0)", "points/ve/H11", None, "negate", True),
             ("cell of gp 0 shrunk 1e-6 (grains overlap)", "points/ve/H11", None, "tiny", True),
             ("cell of gp 0 degenerate (parallel columns)", "points/ve/H21", None, "parallel", True),
             ("reference cell of gp 0 zero", "points/ve/H0_11", 0.0, 0, True),
             ("reference cell of gp 0 1e-300", "points/ve/H0_22", 1e-300, 0, True),
             ("density 0", "points/ve/density", 0.0, 0, True),
             ("density negative", "points/ve/density", -2650.0, 0, True)]
    for column, values in (("i", (-1, 10**6, 2**40)), ("j", (-1, 10**6, 2**40, 0)),
                           ("bonded", (2, -1, 2**40))):
        for value in values:
            rows.append((f"contact {column} of contact 0 = {value}", f"points/contact/{column}",
                         value, 0, True))
    rows += [("contacts unsorted", "points/contact/i", None, "swap", True)]
    for column in ("ft", "moment"):
        for value in (NAN, INF):
            rows.append((f"contact {column} = {value}", f"points/contact/{column}", value, 0, True))
    for column, values in (("contact_kn", (0.0, -1.0, NAN, INF)), ("contact_mu", (NAN, -1.0)),
                           ("contact_nf", (0.0, NAN)), ("contact_fnc", (0.0, -5.0, NAN)),
                           ("dynamics_time_step_factor", (0.0, 2.0, NAN)),
                           ("dynamics_local_damping", (1.5, NAN)), ("tangent_perturbation", (0.0, NAN)),
                           ("dynamics_force_tolerance", (0.0, NAN)),
                           ("dynamics_max_steps", (0, -1, 2**40, 2**62)),
                           ("dynamics_hold_window", (0, -5, 2**33)),
                           ("dynamics_min_steps_per_increment", (0, 2**33)),
                           ("dynamics_integrator", (2, -1)), ("dynamics_solver", (3, -1)),
                           ("dynamics_implicit_max_iterations", (0, 2**33)),
                           ("dynamics_avalanche_windows", (-1, 2**33)),
                           ("tangent_kind", (3, -1)), ("tangent_scheme", (2,)),
                           ("dynamics_trial_start", (2,)), ("steps", (-1,)), ("broken_bonds", (-1,))):
        # A restart compares the contact law with the scene's; the other settings (and a
        # prepared VE's law) are replaced by the scene's, so a damaged one may be refused or not.
        refuse = column.startswith("contact_") and has_macro
        for value in values:
            rows.append((f"setting {column} of gp 0 = {value}", f"points/ve/{column}", value, 0,
                         refuse))
    if has_macro:
        for name, values in (("displacements", (NAN, INF)), ("previous_displacements", (NAN,)),
                             ("load", (NAN, INF, 0.0, -1.0e-3, 1.0e300)), ("path", (NAN, -1.0))):
            for value in values:
                index = 1 if name == "load" and value in (0.0, -1.0e-3, 1.0e300) else 0
                # A path increment <= 0 means "not known yet" (BiaxialStep derives it), a next
                # increment beyond solver.max_increment is cut to it: both valid.
                refuse = not ((name == "path" and value == -1.0) or value == 1.0e300)
                rows.append((f"macro {name}[{index}] = {value}", f"macro/real/{name}", value, index,
                             refuse))
        rows += [("macro step -1", "macro/int/step", -1, 0, True),
                 ("macro step 1e9", "macro/int/step", 10**9, 0, True),
                 ("macro step 2^62", "macro/int/step", 2**62, 0, True),
                 ("curve step column 2^40", "macro/int/curve_step", 2**40, 0, False)]
    return rows


def _apply_special(f, name, how, g0):
    data = f[name][()]
    if how == "copy01":
        data[1] = data[0]
        f_sy = f["points/grain/sy"][()]
        f_sy[1] = f_sy[0]
        rewrite(f, "points/grain/sy", f_sy)
    elif how == "plus1":
        data[0] += 1.0
    elif how == "times10":
        data[g0] *= 10.0
    elif how == "negate":
        data[0] = -data[0]
    elif how == "tiny":
        for column in ("H12", "H21", "H22"):
            other = f[f"points/ve/{column}"][()]
            other[0] *= 1e-6
            rewrite(f, f"points/ve/{column}", other)
        data[0] *= 1e-6
    elif how == "parallel":
        h11, h12 = f["points/ve/H11"][()], f["points/ve/H12"][()]
        h22 = f["points/ve/H22"][()]
        data[0], h22[0] = h11[0], h12[0]
        rewrite(f, "points/ve/H22", h22)
    elif how == "swap":
        j = f["points/contact/j"][()]
        data[[0, 1]], j[[0, 1]] = data[[1, 0]], j[[1, 0]]
        rewrite(f, "points/contact/j", j)
    rewrite(f, name, data)


def state_variants(f, has_macro):
    """The absurd VE (and macro) states of a checkpoint or prepared-VE file."""
    g0 = _rows_of_gp0(f, "grain")
    variants = []
    for label, name, value, index, refuse in _state_values(f, has_macro):
        if value is None:
            mutate = lambda g, n=name, h=index: _apply_special(g, n, h, g0)
        else:
            mutate = lambda g, n=name, v=value, i=index: _set(g, n, v, i)
        variants.append((label, mutate, refuse))
    for table in ("grain", "contact"):
        variants.append((f"10^9 {table} rows declared for the last gp",
                         lambda g, t=table: _inflate(g, t, 10**9), True))
        variants.append((f"2^62 {table} rows declared for gp 0",
                         lambda g, t=table: _set(g, f"points/{t}/row_count", 2**62, 0), True))
    variants.append(("gp_count 10^9 with a matching index",
                     lambda g: _declare_gps(g, 10**9), True))
    return variants + scene_text_variants(f)


def _inflate(f, table, extra):
    """The last gp of `table` declares `extra` more rows; every column is that long (stored as
    nothing), so the index and the columns agree."""
    for name in list(f[f"points/{table}"]):
        if name in ("row_offset", "row_count"):
            continue
        path = f"points/{table}/{name}"
        declare_huge(f, path, f[path].shape[0] + extra)
    count = f[f"points/{table}/row_count"][()]
    count[-1] += extra
    rewrite(f, f"points/{table}/row_count", count)


def _declare_gps(f, n):
    f.attrs["gp_count"] = n
    for table in ("ve", "grain", "contact"):
        for name in ("row_offset", "row_count"):
            declare_huge(f, f"points/{table}/{name}", n)


def scene_text_variants(f):
    """The /scene dataset replaced by hostile texts."""
    base = bytes(f["scene"][()]).decode()
    variants = []
    for label, text in hostile_text.scene_documents(base)[:14]:
        data = np.frombuffer(text.encode("utf-8", "surrogateescape"), dtype=np.uint8)
        variants.append((f"/scene: {label}", lambda g, d=data: rewrite(g, "scene", d), True))
    return variants


def fields_variants(f):
    """Absurd contents of fields.h5: NaN and Inf in the fields and the mesh, a mesh that
    disagrees with nx, ny, element indices outside the nodes, 10^9 elements declared."""
    last = sorted(f["steps"])[-1]
    step = f"steps/{last}"
    variants = []
    for name in ("mesh/nodes", f"{step}/displacement", f"{step}/von_mises_strain",
                 f"{step}/gp_coordinates", f"{step}/cauchy", f"{step}/void_ratio"):
        for value in (NAN, INF):
            variants.append((f"{name}[0] = {value}", lambda g, n=name, v=value: _set(g, n, v, 0), True))
    for value in (-1, 10**6, 2**62):
        variants.append((f"mesh/elements[0, 0] = {value}",
                         lambda g, v=value: _set(g, "mesh/elements", v, (0, 0)), True))
    for key, value in (("nx", 10**9), ("ny", 10**9), ("nx", 0), ("ny", -1), ("nx", 2)):
        variants.append((f"mesh attribute {key} = {value} (the datasets unchanged)",
                         lambda g, k=key, v=value: g["mesh"].attrs.__setitem__(k, v), True))
    variants.append(("10^9 x 1 mesh with every dataset declared that long",
                     lambda g: _inflate_mesh(g, 10**9), True))
    for key in ("step", "axial_strain", "q", "p"):
        for value in (NAN, b"text"):
            variants.append((f"{step} attribute {key} = {value!r}",
                             lambda g, k=key, v=value: g[step].attrs.__setitem__(k, v), True))
    variants.append(("a step group named 'latest'", lambda g: g.copy(step, "steps/latest"), False))
    variants.append(("no step group", lambda g: [g["steps"].__delitem__(s) for s in list(g["steps"])],
                     True))
    return variants


def _inflate_mesh(f, nx):
    f["mesh"].attrs["nx"] = nx
    for name in ("mesh/nodes", "mesh/elements", "mesh/gauss_points"):
        declare_huge(f, name, nx * 8)
    for step in f["steps"]:
        for name in f[f"steps/{step}"]:
            declare_huge(f, f"steps/{step}/{name}", nx * 8)


"""The checks of a fields.h5 before and after its datasets are read: each dataset of the mesh
and of a step must have the shape its mesh (attributes nx, ny) gives it and a numeric type, fit
in this process's memory before it is read, and hold finite numbers (element indices within the
nodes), so that a damaged or foreign file is refused with one FieldsError naming the dataset
rather than a traceback, an exhausted memory or a wrong picture."""
import os
import resource

import numpy as np

STEP_SHAPES = {"displacement": "nodes", "gp_coordinates": "gps", "F": ("gps", 4),
               "green_lagrange": ("gps", 3), "von_mises_strain": "gps1", "cauchy": ("gps", 4),
               "void_ratio": "gps1", "coordination": "gps1", "cohesive_coordination": "gps1",
               "broken_bonds": "gps1", "ve_cost": "gps1"}


class LayoutError(ValueError):
    """Raised here; fields.py turns it into its FieldsError with the file's name."""


def memory_limit():
    """Physical memory, or the address-space limit (ulimit -v) when it is lower: (bytes, why)."""
    physical = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft != resource.RLIM_INFINITY and soft < physical:
        return soft, "the address-space limit (raise it with ulimit -v)"
    return physical, "this machine's physical memory"


def mesh_sizes(attrs):
    """(nodes, elements, gps) of the structured nx x ny Q8 mesh the attributes name."""
    nx, ny = (number(attrs, key, "/mesh", integer=True) for key in ("nx", "ny"))
    if nx < 1 or ny < 1:
        raise LayoutError(f"/mesh attributes nx, ny must be >= 1, got {nx}, {ny}")
    return 3 * nx * ny + 2 * nx + 2 * ny + 1, nx * ny, 4 * nx * ny


def expected_shape(kind, sizes):
    """The shape of a step dataset of `kind` (STEP_SHAPES) on a mesh of `sizes`."""
    nodes, _, gps = sizes
    if isinstance(kind, tuple):
        return (gps, kind[1])
    return {"nodes": (nodes, 2), "gps": (gps, 2), "gps1": (gps,)}[kind]


def checked(group, name, shape, integer=False):
    """Dataset `name` of `group`, read, once its shape, type and size are right."""
    if name not in group or not hasattr(group[name], "dtype"):
        raise LayoutError(f"{group.name}/{name} is missing")
    dataset = group[name]
    if dataset.shape != shape:
        raise LayoutError(f"{group.name}/{name} has shape {dataset.shape}; the mesh needs {shape}")
    if dataset.dtype.kind not in ("iu" if integer else "fiu"):
        raise LayoutError(f"{group.name}/{name} is of type {dataset.dtype}, not "
                          f"{'an integer' if integer else 'a real'} type")
    limit, source = memory_limit()
    needed = int(np.prod(shape, dtype=object)) * max(dataset.dtype.itemsize, 8)
    if needed > limit:
        raise LayoutError(f"{group.name}/{name} declares {needed:.3g} bytes, more than the "
                          f"{limit:.3g} of {source}")
    try:
        values = dataset[()]
    except OSError as error:  # a damaged file fails its checksum
        raise LayoutError(f"{group.name}/{name}: {error}") from None
    if not np.all(np.isfinite(values)):
        raise LayoutError(f"{group.name}/{name} holds a non-finite value")
    return values


def mesh(group):
    """(nx, ny, nodes, elements, gauss_points) of /mesh, checked."""
    sizes = mesh_sizes(group.attrs)
    nodes = checked(group, "nodes", (sizes[0], 2))
    elements = checked(group, "elements", (sizes[1], 8), integer=True)
    if elements.size and (elements.min() < 0 or elements.max() >= sizes[0]):
        raise LayoutError(f"/mesh/elements refers to nodes outside 0..{sizes[0] - 1}")
    gauss_points = checked(group, "gauss_points", (sizes[2], 2))
    return int(group.attrs["nx"]), int(group.attrs["ny"]), nodes, elements, gauss_points


def step(group, sizes):
    """The datasets of one step group, checked against the mesh's sizes."""
    return {name: checked(group, name, expected_shape(kind, sizes), integer=name == "broken_bonds")
            for name, kind in STEP_SHAPES.items()}


def number(attrs, key, where, integer=False):
    """A finite numeric attribute."""
    value = attrs.get(key)
    kind = np.asarray(value).dtype
    wanted = np.integer if integer else np.number
    if value is None or np.ndim(value) != 0 or not np.issubdtype(kind, wanted) or \
            not np.isfinite(value):
        raise LayoutError(f"{where} attribute {key} must be a finite "
                          f"{'integer' if integer else 'number'}, got {value!r}")
    return int(value) if integer else float(value)

"""Reader of fields.h5 (format "csm-fields", version 1 or 2), written by comm/output/FieldsWriter.
Version 2 checksums every dataset (Fletcher32); h5py verifies it on reading and raises OSError."""
import contextlib

import h5py
import numpy as np

from . import fields_layout as layout

STEP_DATASETS = ("displacement", "gp_coordinates", "F", "green_lagrange", "von_mises_strain",
                 "cauchy", "void_ratio", "coordination", "cohesive_coordination",
                 "broken_bonds", "ve_cost")


class FieldsError(ValueError):
    """A file that is not a readable csm-fields file, or a step it does not hold."""


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


class FieldsFile:
    """An open fields.h5: the mesh, the list of steps and the fields of one step on request."""

    def __init__(self, path):
        self.path = path
        try:
            self._file = h5py.File(path, "r")
        except OSError as error:
            raise FieldsError(f"{path}: cannot open as HDF5 ({error})") from None
        if _text(self._file.attrs.get("format", "")) != "csm-fields":
            raise FieldsError(f"{path}: not a csm-fields file (root attribute 'format')")
        if int(self._file.attrs.get("version", -1)) not in (1, 2):  # 2: Fletcher32 per dataset
            raise FieldsError(f"{path}: unsupported csm-fields version "
                              f"{self._file.attrs.get('version')}")
        with self._checking():
            mesh = self._group("mesh")
            self.sizes = layout.mesh_sizes(mesh.attrs)
            self.nx, self.ny, self.nodes, self.elements, self.gauss_points = layout.mesh(mesh)
            self.step_names = sorted(self._group("steps").keys())
        if not self.step_names:
            raise FieldsError(f"{path}: holds no output step")

    @contextlib.contextmanager
    def _checking(self):
        """Turns a layout error into a FieldsError naming the file."""
        try:
            yield
        except layout.LayoutError as error:
            raise FieldsError(f"{self.path}: {error}") from None

    def _group(self, name):
        if not isinstance(self._file.get(name), h5py.Group):
            raise layout.LayoutError(f"/{name} is missing or not a group")
        return self._file[name]

    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def loading(self):
        """The /loading attributes: test, platen, confining_pressure (Pa)."""
        if not isinstance(self._file.get("loading"), h5py.Group):
            raise FieldsError(f"{self.path}: no /loading group (written before csm stored the "
                              f"boundary conditions)")
        attrs = self._file["loading"].attrs
        if "test" not in attrs or "platen" not in attrs:
            raise FieldsError(f"{self.path}: /loading lacks its test or platen attribute")
        with self._checking():
            pressure = layout.number(attrs, "confining_pressure", "/loading")
        return {"test": _text(attrs["test"]), "platen": _text(attrs["platen"]),
                "confining_pressure": pressure}

    def step_attributes(self):
        """(name, step, axial_strain, q, p) of every stored step, in step order."""
        out = []
        with self._checking():
            for name in self.step_names:
                attrs, where = self._group(f"steps/{name}").attrs, f"/steps/{name}"
                out.append((name, layout.number(attrs, "step", where, integer=True),
                            *(layout.number(attrs, k, where) for k in ("axial_strain", "q", "p"))))
        return out

    def nearest_step(self, axial_strain):
        """Name of the stored step whose axial strain is closest to `axial_strain`."""
        rows = self.step_attributes()
        return min(rows, key=lambda r: abs(r[2] - axial_strain))[0]

    def resolve_step(self, step=None, axial_strain=None):
        """A step name from a step number, an axial strain (nearest), or the last step."""
        if step is not None:
            name = f"{int(step):06d}"
            if name not in self.step_names:
                raise FieldsError(f"{self.path}: no step {step}; stored: "
                                  f"{', '.join(self.step_names)}")
            return name
        if axial_strain is not None:
            return self.nearest_step(axial_strain)
        return self.step_names[-1]

    def read_step(self, name):
        """Dict of the step's datasets (numpy arrays) and attributes (step, axial_strain, q, p)."""
        with self._checking():
            group = self._group(f"steps/{name}")
            missing = [d for d in STEP_DATASETS if d not in group]
            if missing:
                raise FieldsError(f"{self.path}: step {name} lacks {', '.join(missing)}")
            data = layout.step(group, self.sizes)
            where = f"/steps/{name}"
            data["step"] = layout.number(group.attrs, "step", where, integer=True)
            data.update({k: layout.number(group.attrs, k, where) for k in ("axial_strain", "q", "p")})
        data["name"] = name
        return data

    def current_nodes(self, step_data):
        return self.nodes + step_data["displacement"]


def element_polygons(nodes, elements):
    """(n_el, 8, 2) polygon of each Q8 element through corners and mid-sides (0,4,1,5,2,6,3,7)."""
    order = np.array([0, 4, 1, 5, 2, 6, 3, 7])
    return nodes[elements[:, order]]


def boundary_segments(nodes, elements):
    """(m, 2, 2) straight segments of the mesh boundary (edges used by one element only)."""
    edges = {}
    for element in elements:
        for a, mid, b in ((0, 4, 1), (1, 5, 2), (2, 6, 3), (3, 7, 0)):
            key = tuple(sorted((element[a], element[b])))
            edges.setdefault(key, []).append((element[a], element[mid], element[b]))
    segments = []
    for uses in edges.values():
        if len(uses) == 1:
            a, mid, b = uses[0]
            segments += [(nodes[a], nodes[mid]), (nodes[mid], nodes[b])]
    return np.array(segments)


def gauss_point_quadrants(nodes, elements):
    """(n_gp, 4, 2): the quarter of its element that each gp stands for, in gp-id order.

    Quarter k joins corner k, the mid-side after it, the element centre (Q8 shape functions at
    the origin: -1/4 corners + 1/2 mid-sides) and the mid-side before it.
    """
    corners = nodes[elements[:, :4]]
    mids = nodes[elements[:, 4:]]
    centre = -0.25 * corners.sum(axis=1) + 0.5 * mids.sum(axis=1)
    quads = []
    for element in range(elements.shape[0]):
        for k in range(4):
            quads.append([corners[element, k], mids[element, k], centre[element],
                          mids[element, (k + 3) % 4]])
    return np.array(quads)


def polygon_areas(polygons):
    """Shoelace areas of (n, m, 2) polygons."""
    x, y = polygons[..., 0], polygons[..., 1]
    return 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))


def element_size(nodes, elements):
    """The square root of the mean element area: the mesh's element size."""
    return float(np.sqrt(np.mean(polygon_areas(element_polygons(nodes, elements)))))

"""ParaView files written by the C++ VtuWriter (csm_synthetic_run, paper mesh 5 x 10), read back
with the xml parser: counts, connectivity, array lengths, and cell data against fields.h5."""
import os
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

import toolsupport
from csmtools.fields import FieldsFile

NX, NY = 5, 10
NODES = (2 * NX + 1) * (2 * NY + 1) - NX * NY
ELEMENTS = NX * NY


def arrays(piece, section):
    """{name: (components, values)} of the DataArrays of a Piece section."""
    out = {}
    for array in piece.find(section).findall("DataArray"):
        values = np.array(array.text.split(), float)
        out[array.get("Name")] = (int(array.get("NumberOfComponents", "1")), values)
    return out


class VtuFilesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.run_dir = toolsupport.synthetic_run("paper")

    def series(self, name):
        collection = ET.parse(os.path.join(self.run_dir, f"{name}.pvd")).getroot().find("Collection")
        return [d.get("file") for d in collection.findall("DataSet")]

    def piece(self, file):
        return ET.parse(os.path.join(self.run_dir, file)).getroot().find("UnstructuredGrid/Piece")

    def test_series_list_every_step_and_files_exist(self):
        for name in ("mesh", "gauss_points"):
            files = self.series(name)
            self.assertEqual(len(files), 3)
            for file in files:
                self.assertTrue(os.path.isfile(os.path.join(self.run_dir, file)), file)

    def test_mesh_file_counts_and_connectivity(self):
        piece = self.piece(self.series("mesh")[-1])
        self.assertEqual(int(piece.get("NumberOfPoints")), NODES)
        self.assertEqual(int(piece.get("NumberOfCells")), ELEMENTS)
        cells = arrays(piece, "Cells")
        connectivity = cells["connectivity"][1].astype(int)
        self.assertEqual(connectivity.size, 8 * ELEMENTS)
        self.assertEqual(connectivity.min(), 0)
        self.assertEqual(connectivity.max(), NODES - 1)
        self.assertEqual(np.unique(connectivity).size, NODES)
        np.testing.assert_array_equal(cells["offsets"][1], 8 * np.arange(1, ELEMENTS + 1))
        np.testing.assert_array_equal(cells["types"][1], np.full(ELEMENTS, 23))
        points = arrays(piece, "Points")["Points"][1].reshape(-1, 3)
        element0 = points[connectivity[:8]]
        # VTK_QUADRATIC_QUAD order: corners counterclockwise from bottom-left, then mid-sides.
        np.testing.assert_allclose(element0[:, :2], [[0, 0], [0.01, 0], [0.01, 0.01], [0, 0.01],
                                                     [0.005, 0], [0.01, 0.005], [0.005, 0.01],
                                                     [0, 0.005]], atol=1e-15)

    def test_array_lengths_match_their_counts(self):
        for series, count_of in (("mesh", {"PointData": NODES, "CellData": ELEMENTS}),
                                 ("gauss_points", {"PointData": 4 * ELEMENTS})):
            piece = self.piece(self.series(series)[0])
            for section, count in count_of.items():
                found = arrays(piece, section)
                self.assertGreater(len(found), 0)
                for name, (components, values) in found.items():
                    self.assertEqual(values.size, components * count, f"{series} {name}")

    def test_fields_file_types_and_shapes(self):
        with h5py.File(os.path.join(self.run_dir, "fields.h5"), "r") as h5:
            self.assertEqual(h5.attrs["format"], "csm-fields")
            self.assertEqual(h5["mesh/elements"].dtype, np.int64)
            self.assertEqual(h5["mesh/elements"].shape, (ELEMENTS, 8))
            self.assertEqual((h5["mesh"].attrs["nx"], h5["mesh"].attrs["ny"]), (NX, NY))
            step = h5["steps/000003"]
            self.assertEqual(step["broken_bonds"].dtype, np.int64)
            self.assertEqual(step["green_lagrange"].shape, (4 * ELEMENTS, 3))
            F = step["F"][()].reshape(-1, 2, 2)
            E = 0.5 * (np.einsum("nki,nkj->nij", F, F) - np.eye(2))
            np.testing.assert_allclose(step["green_lagrange"][()],
                                       np.column_stack([E[:, 0, 0], E[:, 1, 1], E[:, 0, 1]]),
                                       atol=1e-15)

    def test_cell_data_are_element_means_of_the_stored_gp_fields(self):
        piece = self.piece(self.series("mesh")[-1])
        cell = arrays(piece, "CellData")
        with FieldsFile(os.path.join(self.run_dir, "fields.h5")) as fields:
            step = fields.read_step(fields.step_names[-1])
        for name in ("von_mises_strain", "void_ratio", "cohesive_coordination"):
            np.testing.assert_allclose(cell[name][1], step[name].reshape(-1, 4).mean(axis=1),
                                       rtol=1e-14, err_msg=name)
        gp = arrays(self.piece(self.series("gauss_points")[-1]), "Points")["Points"][1]
        np.testing.assert_allclose(gp.reshape(-1, 3)[:, :2], step["gp_coordinates"], rtol=1e-15)


if __name__ == "__main__":
    unittest.main()

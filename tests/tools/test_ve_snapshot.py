"""The VE reader adapter and ve_snapshot on a synthetic VE file in the expected layout."""
import json
import os
import tempfile
import unittest

import h5py
import numpy as np

import toolsupport
from csmtools.ve import VeLayoutError, read_ve_state


class VeSnapshotTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = toolsupport.write_ve_file(os.path.join(self.folder.name, "ve.h5"))

    def tearDown(self):
        self.folder.cleanup()

    def test_reduced_coordinates_and_periodic_branches(self):
        state = read_ve_state(self.path)
        self.assertEqual(len(state.radius), 16)
        np.testing.assert_allclose(state.positions[5], [1.5e-3, 1.5e-3], rtol=1e-12)
        branches = state.branch_vectors()
        # Every contact joins lattice neighbours one spacing apart, across the cell edge too.
        np.testing.assert_allclose(np.linalg.norm(branches, axis=1), 1e-3, rtol=1e-12)
        self.assertEqual(int(state.bonded.sum()), 16)
        self.assertEqual(int(state.broken.sum()), 16)

    def test_missing_datasets_are_all_named(self):
        with h5py.File(self.path, "a") as h5:
            del h5["ve_states/grain/radius"]
            del h5["ve_states/contact/bonded"]
        with self.assertRaises(VeLayoutError) as caught:
            read_ve_state(self.path)
        self.assertIn("grain/radius", str(caught.exception))
        self.assertIn("contact/bonded", str(caught.exception))

    def test_checkpoint_layout_with_row_offsets_and_no_force(self):
        # comm/Checkpoint.hpp: /points/<table>/<column>, per-gp row_offset and row_count.
        path = os.path.join(self.folder.name, "checkpoint_0001.h5")
        with h5py.File(self.path, "r") as source, h5py.File(path, "w") as h5:
            ve = source["ve_states"]
            for table in ("ve", "grain", "contact"):
                for column in ve[table]:
                    values = ve[table][column][()]
                    name = {"s1": "sx", "s2": "sy"}.get(column, column)
                    if table != "contact" or column != "fn":
                        h5.create_dataset(f"points/{table}/{name}", data=np.concatenate([values] * 2))
            for table, rows in (("ve", 1), ("grain", 16), ("contact", 32)):
                h5.create_dataset(f"points/{table}/row_offset", data=[0, rows])
                h5.create_dataset(f"points/{table}/row_count", data=[rows, rows])
            h5["points/grain/radius"][16:] = 0.55e-3  # the second VE's disks overlap by 0.1 mm
        state = read_ve_state(path, index=1)
        self.assertEqual(state.force_source, "overlap")
        np.testing.assert_allclose(state.fn, 0.1e-3, rtol=1e-9)
        np.testing.assert_allclose(state.positions[5], [1.5e-3, 1.5e-3], rtol=1e-12)

    def test_index_out_of_range_is_refused(self):
        with self.assertRaisesRegex(VeLayoutError, "holds 1"):
            read_ve_state(self.path, index=3)

    def test_script_draws_and_counts(self):
        out = os.path.join(self.folder.name, "post")
        done = toolsupport.run_tool("ve_snapshot", self.path, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertGreater(os.path.getsize(os.path.join(out, "ve_snapshot_0.png")), 10000)
        with open(os.path.join(out, "ve_snapshot_0.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        self.assertEqual(summary["contacts"], 32)
        self.assertAlmostEqual(summary["coordination"], 4.0)
        self.assertAlmostEqual(summary["cohesive_coordination"], 2.0)
        self.assertEqual(summary["max_normal_force"], 32.0)
        self.assertEqual(summary["force_source"], "fn")

    def test_script_rejects_a_file_that_is_not_hdf5(self):
        text = os.path.join(self.folder.name, "notes.txt")
        with open(text, "w", encoding="utf-8") as stream:
            stream.write("not a VE")
        toolsupport.assert_refused(self, "not an HDF5 file", "ve_snapshot", text)


if __name__ == "__main__":
    unittest.main()

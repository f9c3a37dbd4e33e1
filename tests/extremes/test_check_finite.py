"""check_finite.py must see a NaN or an infinity in each kind of output file it checks, and pass
the same files when they are finite (the run tests rely on it to fail)."""
import pathlib
import sys
import tempfile

import h5py
import numpy

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import check_finite  # noqa: E402

VTU = """<?xml version="1.0"?><VTKFile><UnstructuredGrid><Piece><PointData>
<DataArray type="Float64" Name="cauchy" format="ascii">1.5 {value} 0</DataArray>
</PointData></Piece></UnstructuredGrid></VTKFile>"""


def write_outputs(folder, bad_kind, value):
    """A curve.csv, a checkpoint-like .h5 and a .vtu, `value` written into the `bad_kind` one."""
    pick = lambda kind: value if kind == bad_kind else "2.5"  # noqa: E731
    (folder / "curve.csv").write_text(f"step,q\n1,{pick('csv')}\n")
    with h5py.File(folder / "checkpoint_0001.h5", "w") as f:
        f["points/grain/sx"] = numpy.array([0.1, float(pick("h5"))])
        f["points/contact/i"] = numpy.array([0, 1])
    (folder / "vtu").mkdir()
    (folder / "vtu" / "mesh_000001.vtu").write_text(VTU.format(value=pick("vtu")))


def status(bad_kind, value):
    with tempfile.TemporaryDirectory() as tmp:
        write_outputs(pathlib.Path(tmp), bad_kind, value)
        return check_finite.main(tmp)


def main():
    failures = [f"{kind} {value}" for kind in ("csv", "h5", "vtu") for value in ("nan", "inf", "-inf")
                if status(kind, value) != 1]
    if status("none", "nan") != 0:
        failures.append("finite outputs rejected")
    with tempfile.TemporaryDirectory() as tmp:
        if check_finite.main(tmp) != 1:
            failures.append("an empty folder passed")
    print("FAIL: " + "; ".join(failures) if failures else "check_finite sees every non-finite value")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

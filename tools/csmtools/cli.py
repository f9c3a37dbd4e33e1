"""What every tool script shares: locating run files, the error policy, the entry point."""
import os
import sys

import h5py

from .band import BandError
from .curve import CurveError
from .fields import FieldsError
from .mohr import MohrError
from .ve import VeLayoutError

KNOWN_ERRORS = (BandError, CurveError, FieldsError, MohrError, VeLayoutError, OSError)


def locate(path, filename):
    """`path` itself if it is a file, else `path/filename`; a clear error if neither exists."""
    candidate = os.path.join(path, filename) if os.path.isdir(path) else path
    if not os.path.isfile(candidate):
        raise FileNotFoundError(f"no {filename} at {path}")
    return candidate


def default_out(path):
    """The `post/` folder of the run that `path` (a run folder or one of its files) belongs to."""
    run = path if os.path.isdir(path) else os.path.dirname(os.path.abspath(path))
    return os.path.join(run, "post")


def add_step_arguments(parser):
    """The arguments of a tool that reads one step of a run: the run, which step, the
    configuration the gps are taken in and the output folder."""
    parser.add_argument("run", help="run folder or fields.h5")
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--step", type=int, help="step number (default: the last stored)")
    which.add_argument("--strain", type=float, help="axial strain in percent (nearest step)")
    parser.add_argument("--configuration", choices=("current", "reference"), default="current",
                        help="analyse on the deformed (default) or the reference gp positions")
    parser.add_argument("--out", help="output folder (default: RUN/post)")


def requested_step(fields, args):
    """The step named by add_step_arguments' --step / --strain (default: the last stored)."""
    strain = None if args.strain is None else args.strain / 100
    return fields.read_step(fields.resolve_step(args.step, strain))


def tool_main(name, build_parser, run, argv=None):
    """Parses argv, runs the tool, prints what it wrote; exit 2 with one message on bad input,
    1 when the tool's summary says its check failed (`failed`)."""
    args = build_parser().parse_args(argv)
    try:
        summary = run(args)
    except KNOWN_ERRORS as error:
        print(f"{name}: error: {error}", file=sys.stderr)
        return 2
    for path in summary.get("files", []):
        print(path)
    return 1 if summary.get("failed") else 0


def assert_hdf5(path):
    """Raises OSError naming the path when it is not an HDF5 file."""
    if not h5py.is_hdf5(path):
        raise OSError(f"{path} is not an HDF5 file")

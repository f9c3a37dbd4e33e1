"""Machine-readable summaries (JSON) and the output folder of a tool."""
import json
import os

import numpy as np


def _plain(value):
    """Converts numpy scalars and arrays to the JSON types they stand for."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating):
        return float(value)
    return value


def write_summary(path, summary):
    """Writes `summary` as indented JSON; returns the path."""
    with open(path, "w", encoding="utf-8") as stream:
        json.dump(_plain(summary), stream, indent=2, sort_keys=True)
        stream.write("\n")
    return path


def output_folder(path):
    """Creates the tool's output folder if needed and returns it."""
    os.makedirs(path, exist_ok=True)
    return path

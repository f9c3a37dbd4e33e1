"""Micro profiles across a shear band (the paper's Figs. 8-10): void ratio e and cohesive
coordination Zc along sections perpendicular to the band axis, the maximum e in the core, the
band width and the zones I-III read from the void ratio.

Sampling (the rule, also written into every summary): the band axis is the one of band.py
(von Mises strain); section k of n crosses it at the fraction k/(n+1) of its chord; a section
collects every gp whose coordinate along the axis lies within half a strip width of the
section line (default strip: one element size, the square root of the mean element area), and
its profile is the gp values against their signed distance x_SB to the axis, unbinned.

Zones (the criterion): with the far-field level e_far = median of the step's void ratio over
all gps (the band covers less than half of the specimen) and the section's core maximum
e_max = its largest gp void ratio, each gp's relative dilation is r = (e - e_far) /
(e_max - e_far); zone I (core) r >= 0.5, zone II (transition) 0.15 <= r < 0.5, zone III
(outside) r < 0.15: the levels of band.py, applied to e instead of the strain.

Width: walking out from the core maximum on either side, the distance where r first falls
below a zone level, linearly interpolated between the two gps that bracket it; the core width
is the distance between the r = 0.5 crossings (the full width at half the dilation), the band
width with its transition zones that between the r = 0.15 crossings. A side on which r never
falls below the level inside the section leaves the width open (null).
"""
from dataclasses import dataclass

import numpy as np

from . import band as geometry
from .fields import boundary_segments

SAMPLING_RULE = (
    "section k of n at k/(n+1) of the band chord; gps whose coordinate along the band axis is "
    "within {half:.4g} m (half the strip width) of the section line; profile = gp values "
    "against signed distance to the axis, unbinned")
ZONE_CRITERION = (
    f"r = (e - e_far) / (e_max - e_far), e_far = median void ratio of the step over all gps, "
    f"e_max = the section's largest gp void ratio: zone I (core) r >= {geometry.CORE_LEVEL}, "
    f"zone II (transition) {geometry.ADJACENT_LEVEL} <= r < {geometry.CORE_LEVEL}, "
    f"zone III (outside) r < {geometry.ADJACENT_LEVEL}")
WIDTH_CRITERION = (
    f"core width = distance between the r = {geometry.CORE_LEVEL} crossings either side of the "
    f"core maximum, band width = between the r = {geometry.ADJACENT_LEVEL} crossings (linear "
    "interpolation between bracketing gps; null when a side does not cross inside the section)")
ZONE_NAMES = {1: "core", 2: "transition", 3: "outside"}


@dataclass
class LocatedBand:
    """A step's band (band.py) with the mesh nodes and gp positions it was found on and the
    step's strain levels."""
    band: geometry.Band
    nodes: np.ndarray
    points: np.ndarray
    far: float
    peak: float


def detect_step_band(fields, step, configuration="current", quantile=0.8,
                     require_localised=False):
    """The band axis of a step on the current or reference gp positions. With
    require_localised, BandError (before any fit) when the von Mises strain shows no
    localisation; otherwise the fit of whatever strain concentration there is."""
    current = configuration == "current"
    nodes = fields.current_nodes(step) if current else fields.nodes
    points = step["gp_coordinates"] if current else fields.gauss_points
    strain = step["von_mises_strain"]
    far, peak = geometry.strain_levels(strain)
    if require_localised and not geometry.is_localised(far, peak):
        raise geometry.BandError(
            f"no shear band at step {step['step']}: the von Mises strain's p95 {peak:.4g} is below "
            f"{geometry.LOCALISED_RATIO} x its median {far:.4g}")
    band = geometry.detect_band(points, strain, boundary_segments(nodes, fields.elements),
                                quantile)
    return LocatedBand(band, nodes, points, far, peak)


def locate_band(fields, step, configuration="current", quantile=0.8):
    """The band of a step; BandError when the von Mises strain shows no localisation."""
    return detect_step_band(fields, step, configuration, quantile, require_localised=True)


def section_fractions(count):
    """Positions k/(count+1), k = 1..count, of the sections along the chord."""
    return [k / (count + 1) for k in range(1, count + 1)]


def crossing(distance, relative, start, level, step):
    """Distance where `relative` first falls below `level` walking from index `start` by
    `step` (+1 or -1), interpolated linearly; None when it never does."""
    i = start
    while 0 <= i + step < len(distance):
        j = i + step
        if relative[j] < level:
            fraction = (relative[i] - level) / (relative[i] - relative[j])
            return float(distance[i] + fraction * (distance[j] - distance[i]))
        i = j
    return None


def _width(low, high):
    return None if low is None or high is None else high - low


def profile_zones(distance, void_ratio, cohesive_coordination, far_void_ratio):
    """Core maximum, zones, zone bounds and widths of one section's profile (module docstring);
    the profile is ordered by distance."""
    distance = np.asarray(distance, float)
    e = np.asarray(void_ratio, float)
    zc = np.asarray(cohesive_coordination, float)
    top = int(np.argmax(e))
    e_max = float(e[top])
    out = {"core_max_void_ratio": e_max, "core_max_distance_m": float(distance[top]),
           "dilation": e_max - far_void_ratio}
    if not e_max > far_void_ratio:
        out.update({"dilating": False, "zone": None, "zone_bounds_m": None,
                    "core_width_m": None, "band_width_m": None, "zone_means": None})
        return out
    zones = geometry.classify_zones(e, far_void_ratio, e_max)
    relative = (e - far_void_ratio) / (e_max - far_void_ratio)
    bounds = {}
    for name, level in (("core", geometry.CORE_LEVEL), ("transition", geometry.ADJACENT_LEVEL)):
        bounds[name] = [crossing(distance, relative, top, level, -1),
                        crossing(distance, relative, top, level, +1)]
    means = {ZONE_NAMES[z]: {"gps": int(np.sum(zones == z)),
                             "void_ratio": float(np.mean(e[zones == z])),
                             "cohesive_coordination": float(np.mean(zc[zones == z]))}
             for z in (1, 2, 3) if np.any(zones == z)}
    out.update({"dilating": True, "zone": zones, "zone_bounds_m": bounds,
                "core_width_m": _width(*bounds["core"]),
                "band_width_m": _width(*bounds["transition"]),
                "core_min_cohesive_coordination": float(np.min(zc[zones == 1])),
                "zone_means": means})
    return out


def sections_across(located, step, fractions, strip_width):
    """The profile and zones of each section (dicts for the summary), in section order."""
    band = located.band
    distance = band.signed_distance(located.points)
    far = float(np.median(step["void_ratio"]))
    sections = []
    for number, fraction in enumerate(fractions, start=1):
        rows = geometry.section(band, located.points, fraction, strip_width / 2)
        if len(rows) < 3:
            raise geometry.BandError(
                f"section {number} (at {fraction:.3g} of the band chord) holds {len(rows)} gps: "
                "widen the strip (--strip-width)")
        profile = {"section": number, "fraction": fraction, "centre_m": band.point_at(fraction),
                   "gp": rows, "distance_m": distance[rows],
                   "void_ratio": step["void_ratio"][rows],
                   "cohesive_coordination": step["cohesive_coordination"][rows]}
        profile.update(profile_zones(profile["distance_m"], profile["void_ratio"],
                                     profile["cohesive_coordination"], far))
        sections.append(profile)
    return far, sections

"""Geometry of a shear band in a gp field: detection, sections across it, zones I-III.

Band detection (the criterion, also written into every summary):
  1. select the gps whose von Mises strain is at or above the `quantile` of the step's field
     (default 0.8: the most strained fifth of the specimen);
  2. weight each selected gp by its excess over that threshold; the band axis passes through
     their weighted centroid along the principal direction of largest weighted second moment
     (a weighted total-least-squares line fit);
  3. the orientation is the axis angle to the horizontal x axis, in [0, 180) degrees, and its
     acute inclination min(angle, 180 - angle);
  4. the band's length is the chord of its axis inside the specimen outline; its thickness is
     the area of the zone-I gps (below) divided by that chord (exact for a straight band of
     constant width crossing the specimen).

Zones (the criterion): with the band level `peak` = the 95th percentile of the von Mises strain
and the far-field level `far` = its median (the band covers less than half of the specimen),
each gp's relative strain is r = (e_vm - far) / (peak - far); zone I (core) r >= 0.5,
zone II (adjacent) 0.15 <= r < 0.5, zone III (outside) r < 0.15.
"""
from dataclasses import dataclass

import numpy as np

CORE_LEVEL = 0.5
ADJACENT_LEVEL = 0.15
PEAK_PERCENTILE = 95.0
# Below this ratio of band to far-field strain the "band" is noise on a homogeneous field.
LOCALISED_RATIO = 1.5

DETECTION_CRITERION = (
    "gps with von Mises strain >= its {quantile:.2f} quantile, weighted by their excess over it; "
    "axis = weighted centroid + principal direction of the weighted second moment; "
    "thickness = area of zone-I gps / chord of the axis in the specimen")
ZONE_CRITERION = (
    f"r = (e_vm - median) / (p{PEAK_PERCENTILE:.0f} - median) of the step's von Mises strain: "
    f"zone I r >= {CORE_LEVEL}, zone II {ADJACENT_LEVEL} <= r < {CORE_LEVEL}, "
    f"zone III r < {ADJACENT_LEVEL}")


class BandError(ValueError):
    """A field in which no band can be located."""


@dataclass
class Band:
    """A straight band: its axis (centre, unit direction, unit normal) and its extent."""
    centre: np.ndarray
    direction: np.ndarray
    normal: np.ndarray
    angle_deg: float
    chord: tuple
    quantile: float

    @property
    def inclination_deg(self):
        return min(self.angle_deg, 180.0 - self.angle_deg)

    @property
    def length(self):
        return self.chord[1] - self.chord[0]

    def signed_distance(self, points):
        """Distance of points to the axis, positive on the side of the normal."""
        return (np.asarray(points) - self.centre) @ self.normal

    def along(self, points):
        """Coordinate of points along the axis, from the centre."""
        return (np.asarray(points) - self.centre) @ self.direction

    def point_at(self, fraction):
        """The axis point at `fraction` of the chord (0 and 1 on the outline)."""
        s = self.chord[0] + fraction * self.length
        return self.centre + s * self.direction


def fit_axis(points, strain, quantile=0.8):
    """Centre, unit direction and angle (deg, [0, 180)) of the band axis (steps 1-3 above)."""
    points, strain = np.asarray(points, float), np.asarray(strain, float)
    threshold = np.quantile(strain, quantile)
    weights = strain - threshold
    selected = weights > 0
    if np.count_nonzero(selected) < 3:
        raise BandError("fewer than three gps above the strain quantile: no band to fit "
                        "(is the field uniform?)")
    w = weights[selected]
    p = points[selected]
    centre = (w[:, None] * p).sum(axis=0) / w.sum()
    d = p - centre
    moment = (w[:, None, None] * d[:, :, None] * d[:, None, :]).sum(axis=0) / w.sum()
    values, vectors = np.linalg.eigh(moment)
    direction = vectors[:, 1]
    if direction[0] < 0 or (direction[0] == 0 and direction[1] < 0):
        direction = -direction
    angle = float(np.degrees(np.arctan2(direction[1], direction[0]))) % 180.0
    return centre, direction, angle


def chord_in_outline(centre, direction, segments):
    """(s_min, s_max) where the line centre + s*direction crosses the outline segments."""
    hits = []
    for a, b in segments:
        edge = b - a
        matrix = np.column_stack([direction, -edge])
        if abs(np.linalg.det(matrix)) < 1e-14 * (np.linalg.norm(edge) + 1e-300):
            continue
        s, t = np.linalg.solve(matrix, a - centre)
        if -1e-9 <= t <= 1 + 1e-9:
            hits.append(s)
    if len(hits) < 2:
        raise BandError("the band axis does not cross the specimen outline twice")
    return float(min(hits)), float(max(hits))


def detect_band(points, strain, outline_segments, quantile=0.8):
    """The Band of a field (module docstring, steps 1-4 except the thickness)."""
    centre, direction, angle = fit_axis(points, strain, quantile)
    normal = np.array([-direction[1], direction[0]])
    chord = chord_in_outline(centre, direction, outline_segments)
    return Band(centre, direction, normal, angle, chord, quantile)


def strain_levels(strain):
    """(far, peak): the median and the 95th percentile of a von Mises strain field."""
    strain = np.asarray(strain, float)
    return float(np.median(strain)), float(np.percentile(strain, PEAK_PERCENTILE))


def is_localised(far, peak):
    """True when the band level stands out from the far field by LOCALISED_RATIO at least."""
    return peak >= LOCALISED_RATIO * far and peak > far


def classify_zones(strain, far, peak, core=CORE_LEVEL, adjacent=ADJACENT_LEVEL):
    """Zone 1, 2 or 3 of each value by its relative strain r = (e - far) / (peak - far)."""
    if not peak > far:
        raise BandError(f"band level {peak:g} is not above the far-field level {far:g}: "
                        "no localisation to classify")
    r = (np.asarray(strain, float) - far) / (peak - far)
    return np.where(r >= core, 1, np.where(r >= adjacent, 2, 3))


def band_thickness(band, zones, areas):
    """Area of the zone-I gps divided by the band's chord."""
    return float(np.sum(np.asarray(areas)[np.asarray(zones) == 1]) / band.length)


def angular_resolution_deg(band, points):
    """The angle one gp spacing subtends over the band's chord, atan(h / length), h the median
    distance from a gp to its nearest neighbour: moving the gps that define one end of the
    axis by one row turns it by about this much, so band angles closer than it are not told
    apart by the mesh."""
    points = np.asarray(points, float)
    gaps = np.linalg.norm(points[:, None, :] - points[None, :, :], axis=2)
    np.fill_diagonal(gaps, np.inf)
    spacing = float(np.median(gaps.min(axis=1)))
    return float(np.degrees(np.arctan2(spacing, band.length)))


def section(band, points, fraction, half_width):
    """Indices of the gps within `half_width` of the line across the band at `fraction` of its
    chord, ordered by signed distance to the axis."""
    s0 = band.chord[0] + fraction * band.length
    near = np.flatnonzero(np.abs(band.along(points) - s0) <= half_width)
    return near[np.argsort(band.signed_distance(np.asarray(points)[near]))]

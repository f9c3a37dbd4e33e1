"""Which diagonal a shear band runs on and which platen corner it heads for, from the band's
axis (csmtools/band.py) and the specimen outline.

The specimen's corners are the outline nodes extreme in x + y and x - y (bottom-left,
bottom-right, top-right, top-left; the rectangle's corners in the reference configuration).
The axis meets the outline at its two chord ends. When the centre of the scene's weakened block
(localisation.element and block) lies within one element size of the axis, the band comes from
the weak element and heads for the corner nearest to the end farther from it; otherwise it
heads for the corner nearest to either end and comes from the face of the other end. The
diagonal follows from the axis angle: rising to the right (angle < 90 deg) is the
bottom-left/top-right diagonal, falling to the right the top-left/bottom-right one.
"""
import numpy as np

CORNERS = ("bottom-left", "bottom-right", "top-right", "top-left")
COURSE_CRITERION = (
    "from the weak element when the weakened block's centre is within one element size of the "
    "band axis, heading for the specimen corner nearest to the axis end farther from it; else "
    "heading for the corner nearest to either end of the axis in the outline, from the face of "
    "the other end; diagonal from the axis angle (< 90 deg: bottom-left/top-right)")


def corners(nodes):
    """(4, 2) corner points of an outline, in CORNERS order."""
    nodes = np.asarray(nodes, float)
    s, d = nodes[:, 0] + nodes[:, 1], nodes[:, 0] - nodes[:, 1]
    return nodes[[np.argmin(s), np.argmax(d), np.argmax(s), np.argmin(d)]]


def face_of(point, nodes):
    """The face of the specimen's bounding box (left, right, bottom, top) nearest to a point."""
    low, high = np.min(nodes, axis=0), np.max(nodes, axis=0)
    gaps = {"left": point[0] - low[0], "right": high[0] - point[0],
            "bottom": point[1] - low[1], "top": high[1] - point[1]}
    return min(gaps, key=lambda face: abs(gaps[face]))


def weak_block_centre(scene, nodes, elements):
    """Centre of the weakened block of a scene dict (its corner nodes' mean) on `nodes`, None
    when the scene has no weak_element trigger."""
    local = (scene or {}).get("localisation") or {}
    if local.get("trigger") != "weak_element":
        return None
    nx = int(scene["specimen"]["nx"])
    (ix, iy), (bx, by) = local.get("element", (0, 0)), local.get("block", (1, 1))
    block = [row * nx + column for row in range(iy, iy + by) for column in range(ix, ix + bx)]
    return np.mean(np.asarray(nodes)[np.asarray(elements)[block, :4]].reshape(-1, 2), axis=0)


def band_course(band, nodes, element_size, weak_centre=None):
    """The course of a Band across the specimen whose mesh nodes are `nodes` (module
    docstring): diagonal, the corner it heads for and its distance, where it comes from."""
    ends = [band.point_at(0.0), band.point_at(1.0)]
    points = corners(nodes)
    gaps = np.array([[np.linalg.norm(end - corner) for corner in points] for end in ends])
    near_weak = weak_centre is not None and \
        abs(float(band.signed_distance(weak_centre))) <= element_size
    if near_weak:
        end = int(np.argmax([np.linalg.norm(e - weak_centre) for e in ends]))
        corner = int(np.argmin(gaps[end]))
        origin = "weak element"
    else:
        end, corner = np.unravel_index(np.argmin(gaps), gaps.shape)
        origin = f"{face_of(ends[1 - end], nodes)} face"
    return {"diagonal": "bottom-left/top-right" if band.angle_deg < 90 else
                        "top-left/bottom-right",
            "heads_for": CORNERS[corner], "corner_distance_m": float(gaps[end, corner]),
            "from": origin, "course": f"{origin} → {CORNERS[corner]}"}

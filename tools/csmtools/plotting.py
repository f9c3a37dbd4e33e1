"""Figure helpers: the Agg backend, saving, and drawing a Q8 mesh (filled or as outline)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402


def new_figure(columns=1, rows=1, width=4.5, height=4.0):
    figure, axes = plt.subplots(rows, columns, figsize=(width * columns, height * rows),
                                squeeze=False)
    return figure, axes


def save(figure, path):
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return path


def draw_polygons(axis, polygons, values, norm=None, cmap="viridis", edges="face"):
    """Filled polygons coloured by `values`; returns the collection for a colour bar."""
    collection = PolyCollection(polygons, array=values, cmap=cmap, norm=norm, edgecolors=edges,
                                linewidths=0.3)
    axis.add_collection(collection)
    axis.autoscale_view()
    axis.set_aspect("equal")
    return collection


def draw_outline(axis, segments, **style):
    axis.add_collection(LineCollection(segments, **style))
    axis.autoscale_view()


def colorbar(figure, mappable, axis, label):
    figure.colorbar(mappable, ax=axis, label=label, shrink=0.85)

"""Figures for a calibration report: confusion heatmaps and reliability diagrams.

- Confusion heatmaps: one 2x2 panel per stratum (an OS, say) of the normalized
  confusion in the paper's Table 1 order: rows true 1, true 0; columns judged 1,
  judged 0; cells TP, FN / FP, TN as fractions of all the stratum's episodes. All
  panels share one colour scale, so shades compare across strata.
- Reliability diagram: per bin the mean predicted P(yes) against the fraction of true
  positives, with the diagonal a calibrated judge lies on; marker areas and a bar
  panel below show how many episodes each bin holds (a far-off point in a bin of 3
  episodes means little).

Rendering uses the Agg canvas on a bare ``Figure``: no pyplot, so no global backend
switch, no window and no figure registry to leak. A fixed style, a fixed dpi and no
"Software" metadata make the PNG bytes a function of the input alone. The PNG is
rendered in memory and written through a temporary file in the target directory and
a rename, so a failure leaves no partial file. matplotlib is imported on first use:
it costs about half a second, which ``import cua_bench.calibration`` should not pay.
"""

from __future__ import annotations

import io
import math
from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from cua_bench.calibration.probability import ReliabilityBins
from cua_bench.calibration.rates import CalibrationError
from cua_bench.io import atomic_write_bytes

if TYPE_CHECKING:
    from matplotlib.figure import Figure

DPI = 120
CELLS = (("TP", "FN"), ("FP", "TN"))
ROWS = ("true 1", "true 0")
COLUMNS = ("judged 1", "judged 0")


def _figure(**kwargs) -> Figure:
    """A Figure on an Agg canvas, outside pyplot."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(layout="constrained", **kwargs)
    FigureCanvasAgg(fig)
    return fig


def _style():
    # The default style, not the user's matplotlibrc: the same input gives the same bytes.
    import matplotlib.style

    return matplotlib.style.context("default")


def _save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI, metadata={"Software": None})
    atomic_write_bytes(path, buf.getvalue())
    return path


# --- confusion heatmaps ----------------------------------------------------------------


def _normalized(stratum: str, cells) -> np.ndarray:
    values = np.asarray(cells, dtype=float)
    if values.shape != (4,):
        raise CalibrationError(
            f"stratum {stratum!r}: a confusion is 4 numbers (TP, FN, FP, TN), got {cells!r}"
        )
    if not np.isfinite(values).all() or (values < 0).any() or values.sum() <= 0:
        raise CalibrationError(
            f"stratum {stratum!r}: confusion cells must be finite, >= 0 and not all 0, "
            f"got {cells!r}"
        )
    return (values / values.sum()).reshape(2, 2)


def plot_confusion_heatmaps(
    path: str | Path,
    matrices: Mapping[str, tuple[float, float, float, float]],
    *,
    title: str,
) -> Path:
    """One normalized 2x2 confusion heatmap per stratum, written as a PNG to ``path``.

    ``matrices`` maps a stratum name to (TP, FN, FP, TN), as counts or fractions; each
    is divided by its own total.
    """
    if not matrices:
        raise CalibrationError("no strata to plot")
    grids = {name: _normalized(name, cells) for name, cells in matrices.items()}
    vmax = max(float(g.max()) for g in grids.values())
    ncols = min(len(grids), 3)
    nrows = math.ceil(len(grids) / ncols)
    with _style():
        fig = _figure(figsize=(3.1 * ncols + 1.0, 2.9 * nrows + 0.6))
        axes = np.atleast_1d(fig.subplots(nrows, ncols, squeeze=False)).ravel()
        image = None
        for ax, (name, grid) in zip(axes, grids.items(), strict=False):
            # nearest: resampling a 2x2 image with antialiasing costs most of the render
            image = ax.imshow(grid, cmap="Blues", vmin=0.0, vmax=vmax, interpolation="nearest")
            ax.set_title(name)
            ax.set_xticks([0, 1], COLUMNS)
            ax.set_yticks([0, 1], ROWS)
            for i in range(2):
                for j in range(2):
                    # White text on dark cells, black on light ones.
                    colour = "white" if grid[i, j] > 0.6 * vmax else "black"
                    ax.text(
                        j,
                        i,
                        f"{grid[i, j]:.3f}\n{CELLS[i][j]}",
                        ha="center",
                        va="center",
                        color=colour,
                        fontsize=11,
                    )
        for ax in axes[len(grids) :]:
            ax.set_axis_off()
        fig.colorbar(image, ax=list(axes), label="fraction of episodes", shrink=0.85)
        fig.suptitle(title)
        return _save(fig, path)


# --- reliability diagram ---------------------------------------------------------------


def _series(bins) -> dict[str, ReliabilityBins]:
    if isinstance(bins, ReliabilityBins):
        return {"judge": bins}
    if not isinstance(bins, Mapping) or not bins:
        raise CalibrationError("reliability: give ReliabilityBins or a non-empty dict of them")
    for name, b in bins.items():
        if not isinstance(b, ReliabilityBins):
            raise CalibrationError(f"stratum {name!r}: not ReliabilityBins: {type(b).__name__}")
    return dict(bins)


def plot_reliability(
    path: str | Path,
    bins: ReliabilityBins | Mapping[str, ReliabilityBins],
    *,
    title: str,
) -> Path:
    """A reliability diagram (one curve per stratum) over a bar panel of bin counts."""
    series = _series(bins)
    for name, b in series.items():
        if b.n == 0:
            raise CalibrationError(f"stratum {name!r}: no episodes in the reliability bins")
    biggest = max(int(b.count.max()) for b in series.values())
    with _style():
        fig = _figure(figsize=(6.4, 6.4))
        top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=(3, 1))
        top.plot([0, 1], [0, 1], ls="--", color="0.5", lw=1, label="calibrated")
        width = 1.0 / len(series)
        for i, (name, b) in enumerate(series.items()):
            full = b.count > 0
            label = f"{name} (ECE {b.ece():.3f}, n = {b.n})"
            (line,) = top.plot(b.mean_p[full], b.frac_pos[full], "-", lw=1.2, label=label)
            # Marker area grows with the bin's episodes.
            sizes = 15 + 185 * b.count[full] / biggest
            top.scatter(b.mean_p[full], b.frac_pos[full], s=sizes, color=line.get_color())
            bin_width = b.upper - b.lower
            left = b.lower + bin_width * (i * width + 0.05)
            bottom.bar(
                left,
                b.count,
                width=bin_width * width * 0.9,
                align="edge",
                color=line.get_color(),
            )
        top.set_xlim(0, 1)
        top.set_ylim(-0.02, 1.02)
        top.set_ylabel("fraction positive (y = 1)")
        top.set_title(title)
        top.legend(loc="upper left", fontsize=9)
        top.grid(alpha=0.3)
        bottom.set_xlabel("mean predicted P(yes)")
        bottom.set_ylabel("episodes")
        bottom.grid(alpha=0.3, axis="y")
        return _save(fig, path)

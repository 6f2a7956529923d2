"""The few plotting helpers the curves and reports share (matplotlib, off-screen)."""

from __future__ import annotations

import io
from pathlib import Path

from cirn_mj.core.files import atomic_write


def figure(width: float = 6.4, height: float = 3.6, ncols: int = 1):
    """A (figure, axes) pair on the non-interactive backend (`ncols` > 1: a row of axes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(1, ncols, figsize=(width, height), dpi=110)


def success_axes(ax, title: str, ylabel: str = "success rate (%)", xlabel: str = "training episodes") -> None:
    """Labels, a 0-100 range and a light grid for a success-rate plot."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_ylim(0, 100)
    ax.set_title(title)
    ax.grid(alpha=0.3)


def save_png(fig, path: str | Path, tight: bool = True) -> Path:
    """Write the figure as PNG atomically and close it (`tight`: lay it out first; False
    where the caller has laid it out itself, e.g. around a figure legend)."""
    import matplotlib.pyplot as plt

    if tight:
        fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return atomic_write(path, buffer.getvalue())

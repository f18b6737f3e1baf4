"""PNG output shared by every figure (matplotlib, Agg backend): same figure, same bytes."""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

#: Fixed PNG metadata so that the same figure gives the same bytes.
PNG_METADATA = {"Software": "passnav"}


def figure_png(fig, dpi: int = 100) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata=PNG_METADATA)
    plt.close(fig)
    return buf.getvalue()

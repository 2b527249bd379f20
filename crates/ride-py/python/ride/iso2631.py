"""ISO 2631-1 frequency weightings (ISO 8041-1 analog transfer functions, band limiting included)."""

from ._ride import iso2631_weighting as _weighting

__all__ = ["weighting"]


def weighting(curve, freqs):
    """The complex weighting `curve` (Wk, Wd, Wf, Wc, We, Wj or Wb) at `freqs` (Hz), as a
    complex128 array of the same shape."""
    return _weighting(curve, freqs)

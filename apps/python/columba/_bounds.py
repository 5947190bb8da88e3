"""Box bounds as SciPy and pygmo users write them."""

import numpy as np


def bounds_pair(bounds):
    """(lower, upper) numpy arrays from SciPy's sequence of (min, max) pairs, a
    scipy.optimize.Bounds (or anything with lb and ub), or pygmo's (lower, upper) tuple."""
    if hasattr(bounds, "lb") and hasattr(bounds, "ub"):
        return np.asarray(bounds.lb, dtype=float), np.asarray(bounds.ub, dtype=float)
    if isinstance(bounds, tuple) and len(bounds) == 2 and np.ndim(bounds[0]) == 1:
        return np.asarray(bounds[0], dtype=float), np.asarray(bounds[1], dtype=float)
    pairs = np.asarray(bounds, dtype=float)
    if pairs.ndim != 2 or pairs.shape[1] != 2:
        raise ValueError(
            "bounds: give a sequence of (min, max) pairs (SciPy's form), a "
            "scipy.optimize.Bounds, or a tuple (lower, upper) of two sequences (pygmo's form); "
            f"got an array of shape {pairs.shape}")
    return pairs[:, 0].copy(), pairs[:, 1].copy()


class Box:
    """A pygmo-style problem of which only the bounds and the constraint counts are known: what
    ask/tell runs on when its values come from outside."""

    def __init__(self, lower, upper, nec=0, nic=0, name="ask_tell"):
        self._bounds = (lower, upper)
        self._nec, self._nic, self._name = nec, nic, name

    def fitness(self, x):
        raise RuntimeError(f"problem '{self._name}' has no fitness: its values come from tell()")

    def get_bounds(self):
        return self._bounds

    def get_nec(self):
        return self._nec

    def get_nic(self):
        return self._nic

    def get_name(self):
        return self._name

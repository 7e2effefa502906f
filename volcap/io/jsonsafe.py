"""Plain JSON values from results: what RESULT.json and evaluation reports are written with.

Strict JSON has no tuples, numpy types, paths, NaN or infinity; undefined numbers
(a metric over no frames, an infinite cost) are written as ``null``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

__all__ = ["json_safe"]


def json_safe(x):
    """``x`` with tuples as lists, numpy values as Python numbers, paths as strings and
    non-finite floats as None, recursively (mapping keys become strings).

    Examples
    --------
    >>> json_safe({"a": (1.0, float("nan")), 2: np.float32(0.5)})
    {'a': [1.0, None], '2': 0.5}
    """
    if isinstance(x, dict):
        return {str(k): json_safe(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [json_safe(v) for v in x]
    if isinstance(x, np.ndarray):
        return json_safe(x.tolist())
    if isinstance(x, np.generic):
        return json_safe(x.item())
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, Path):
        return str(x)
    return x

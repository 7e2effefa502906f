"""Front and back: the feet's evidence for a fitted body's facing.

The capsule body is nearly symmetric front to back (:mod:`volcap.body.sides`): a fit
facing backwards explains most of the hull about as well as one facing forwards.
The feet are the part that is not: a foot reaches 15-20 cm forward of the ankle and
only a few centimetres behind it, and the ankle's limits keep the fitted foot in a
cone about the body's forward direction. A backwards fit therefore leaves the toes'
voxels unexplained (its foot turns into the heel or the shin), but the fit's own
voxel term samples too few voxels (a few hundred over the whole hull) for the toes
to count. :func:`feet_cost` scores every hull voxel around each fitted ankle
against the lower-leg capsules; :func:`selection_cost` adds it to the fit's cost
when the frame's facing hypotheses are compared (section 2.4 extension, after the
foot models of Mikic et al., IJCV 2003).
"""

from __future__ import annotations

import numpy as np

from volcap.aot import kernels
from volcap.body.skeleton import END_BONES, JOINTS, PARENT

__all__ = ["feet_cost", "selection_cost"]

_J = {n: i for i, n in enumerate(JOINTS)}
#: Capsule indices (bone ending at joint j is capsule j - 1) of both shins and feet.
_LOWER_LEG = np.array([_J["ankle_l"], _J["foot_l"], _J["ankle_r"], _J["foot_r"]], np.int64) - 1
_ANKLES = np.array([_J["ankle_l"], _J["ankle_r"]], np.int64)
_PARENT = np.array(PARENT, np.int64)
_END = np.isin(np.arange(len(JOINTS)), sorted(END_BONES))
_kern = kernels("volcap.body._pose_kernel")


def feet_cost(positions: np.ndarray, radii: np.ndarray, voxels: np.ndarray,
              reach_m: float, min_voxels: int = 5) -> float:
    """How badly the fitted shins and feet explain the hull around the ankles (m^2).

    For each ankle, the hull voxels within ``reach_m`` of it (the foot's length:
    toes and heel) are measured to the nearest of the four lower-leg capsules
    (both shins and feet, so feet side by side explain each other); the cost is
    the sum over the two ankles of the mean squared distance outside that surface.

    Parameters
    ----------
    positions : ndarray (20, 3)
        Fitted joint positions, metres (:data:`volcap.body.skeleton.JOINTS` order).
    radii : ndarray (20,)
        Capsule radii (``BodyDims.radii()``), metres.
    voxels : ndarray (n, 3)
        All hull voxel centres, metres.
    reach_m : float
        Radius of the ball about each ankle (the foot's length, ``BodyDims.foot``).
    min_voxels : int
        An ankle with fewer hull voxels about it (outside the hull) adds nothing.

    Returns
    -------
    float
        Sum over ankles of mean squared uncovered distance, m^2.

    References
    ----------
    Mikic, Trivedi, Hunter, Cosman, "Human body model acquisition and tracking
    using voxel data", IJCV 53(3), 2003 (voxel-to-body-part distances).
    """
    return float(_kern.feet_kernel(
        np.ascontiguousarray(positions, float), np.ascontiguousarray(radii, float), _PARENT,
        _END, np.ascontiguousarray(np.asarray(voxels, float).reshape(-1, 3)), float(reach_m),
        int(min_voxels), _LOWER_LEG, _ANKLES))


def selection_cost(fit_cost: float, feet: float, w_feet: float) -> float:
    """The cost by which a frame's fitted hypotheses are compared: fit cost plus feet term.

    Parameters
    ----------
    fit_cost : float
        The fit's least-squares cost (:class:`volcap.body.fit.FitResult`), m^2.
    feet : float
        :func:`feet_cost` of that fit, m^2.
    w_feet : float
        Weight of the feet term (``BodyFitParams.w_feet``).
    """
    return float(fit_cost) + float(w_feet) * float(feet)

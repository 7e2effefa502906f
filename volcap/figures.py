"""Analytic solids with known topology, for ground-truth tests and the demo.

Every shape is a frozen dataclass in world metres with two vectorised, exact
methods: ``sdf(points)`` (signed distance, negative inside; exact for the
primitives, a lower bound for unions' exteriors is not needed because a union
takes the minimum, which is exact for "inside or not") and ``contains(points)``
(``sdf <= 0``). :func:`to_volume` samples a shape on a voxel grid whose centres
lie on multiples of the pitch, as trimesh's ``voxelized`` does, so our grids and
trimesh's agree voxel for voxel.

The named figures (:func:`stick_figure`, :func:`ball`, :func:`torus`) are the
analytic stand-ins for the paper's captured volumes (section 2.1, Fig. 2): a
capsule person whose skeleton must be a tree with 5 ends (Fig. 5a), and one with
joined hands whose skeleton must hold exactly one loop (Fig. 5c-h).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from volcap.volume import Volume

__all__ = ["Ball", "Box", "Capsule", "Torus", "Union", "to_volume",
           "stick_figure", "ball", "torus", "bounds"]


def _points(points) -> np.ndarray:
    p = np.asarray(points, dtype=np.float64)
    if p.ndim == 1 and p.shape == (3,):
        p = p[None]
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (n, 3), got {p.shape}")
    return p


def _vec3(value, name) -> np.ndarray:
    v = np.asarray(value, dtype=np.float64).reshape(-1)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise ValueError(f"{name} must be 3 finite numbers (metres), got {value!r}")
    return v


def _positive(value, name) -> float:
    v = float(value)
    if not np.isfinite(v) or v <= 0:
        raise ValueError(f"{name} must be a positive number of metres, got {value!r}")
    return v


class _Shape:
    def contains(self, points) -> np.ndarray:
        """``True`` for points (n, 3) in metres inside or on the surface."""
        return self.sdf(points) <= 0.0

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - abstract
        raise NotImplementedError


@dataclass(frozen=True, eq=False)
class Ball(_Shape):
    """Solid ball of ``radius`` metres around ``center``."""

    center: np.ndarray
    radius: float

    def __post_init__(self):
        object.__setattr__(self, "center", _vec3(self.center, "Ball.center"))
        object.__setattr__(self, "radius", _positive(self.radius, "Ball.radius"))

    def sdf(self, points) -> np.ndarray:
        return np.linalg.norm(_points(points) - self.center, axis=1) - self.radius

    def bounds(self):
        return self.center - self.radius, self.center + self.radius


@dataclass(frozen=True, eq=False)
class Box(_Shape):
    """Axis-aligned solid box between corners ``lo`` and ``hi`` (metres)."""

    lo: np.ndarray
    hi: np.ndarray

    def __post_init__(self):
        lo, hi = _vec3(self.lo, "Box.lo"), _vec3(self.hi, "Box.hi")
        if np.any(hi <= lo):
            raise ValueError(f"Box.hi must exceed Box.lo on every axis, got {lo} .. {hi}")
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)

    def sdf(self, points) -> np.ndarray:
        p = _points(points)
        c, h = (self.lo + self.hi) / 2, (self.hi - self.lo) / 2
        q = np.abs(p - c) - h
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
        inside = np.minimum(q.max(axis=1), 0.0)
        return outside + inside

    def bounds(self):
        return self.lo.copy(), self.hi.copy()


@dataclass(frozen=True, eq=False)
class Capsule(_Shape):
    """Points within ``radius`` metres of the segment ``a``-``b``."""

    a: np.ndarray
    b: np.ndarray
    radius: float

    def __post_init__(self):
        object.__setattr__(self, "a", _vec3(self.a, "Capsule.a"))
        object.__setattr__(self, "b", _vec3(self.b, "Capsule.b"))
        object.__setattr__(self, "radius", _positive(self.radius, "Capsule.radius"))

    def sdf(self, points) -> np.ndarray:
        p = _points(points)
        ab = self.b - self.a
        denom = float(ab @ ab)
        if denom == 0.0:  # degenerate capsule = ball
            t = np.zeros(len(p))
        else:
            t = np.clip((p - self.a) @ ab / denom, 0.0, 1.0)
        closest = self.a + t[:, None] * ab
        return np.linalg.norm(p - closest, axis=1) - self.radius

    def bounds(self):
        return (np.minimum(self.a, self.b) - self.radius,
                np.maximum(self.a, self.b) + self.radius)


@dataclass(frozen=True, eq=False)
class Torus(_Shape):
    """Solid torus: tube of radius ``minor`` around a circle of radius ``major``
    centred at ``center`` in the plane normal to ``axis`` (metres)."""

    center: np.ndarray
    major: float
    minor: float
    axis: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))

    def __post_init__(self):
        object.__setattr__(self, "center", _vec3(self.center, "Torus.center"))
        major = _positive(self.major, "Torus.major")
        minor = _positive(self.minor, "Torus.minor")
        if minor >= major:
            raise ValueError(f"Torus.minor ({minor}) must be smaller than Torus.major ({major}) "
                             "or the torus has no hole")
        axis = _vec3(self.axis, "Torus.axis")
        n = np.linalg.norm(axis)
        if n == 0:
            raise ValueError("Torus.axis must be a non-zero vector")
        object.__setattr__(self, "major", major)
        object.__setattr__(self, "minor", minor)
        object.__setattr__(self, "axis", axis / n)

    def sdf(self, points) -> np.ndarray:
        p = _points(points) - self.center
        h = p @ self.axis
        radial = np.linalg.norm(p - h[:, None] * self.axis, axis=1)
        return np.hypot(radial - self.major, h) - self.minor

    def bounds(self):
        # The circle's extent along world axis e is major * sqrt(1 - axis_e^2).
        ext = self.major * np.sqrt(np.clip(1.0 - self.axis ** 2, 0.0, 1.0)) + self.minor
        return self.center - ext, self.center + ext


@dataclass(frozen=True, eq=False)
class Union(_Shape):
    """Union of shapes; ``sdf`` is the minimum of the parts' (exact for the sign)."""

    parts: tuple

    def __post_init__(self):
        parts = tuple(self.parts)
        if not parts:
            raise ValueError("Union.parts must hold at least one shape")
        for p in parts:
            if not hasattr(p, "sdf") or not hasattr(p, "bounds"):
                raise ValueError(f"Union.parts: {p!r} is not a shape")
        object.__setattr__(self, "parts", parts)

    def sdf(self, points) -> np.ndarray:
        p = _points(points)
        return np.min([s.sdf(p) for s in self.parts], axis=0)

    def bounds(self):
        los, his = zip(*(s.bounds() for s in self.parts))
        return np.min(los, axis=0), np.max(his, axis=0)


def bounds(shape) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounding box ``(lo, hi)`` of a shape, metres."""
    return shape.bounds()


def to_volume(shape, pitch: float = 0.02, margin_m: float = 0.06) -> Volume:
    """Sample ``shape`` at voxel centres on multiples of ``pitch``.

    Parameters
    ----------
    shape : Ball, Box, Capsule, Torus or Union
        The solid, in metres.
    pitch : float
        Voxel edge length, metres (the paper uses 2 cm, section 3.1).
    margin_m : float
        Empty margin kept around the shape's bounding box, metres.

    Returns
    -------
    Volume
        Occupancy ``True`` where the voxel centre is inside the shape;
        ``origin`` is an integer multiple of ``pitch``.
    """
    pitch = _positive(pitch, "pitch")
    if not np.isfinite(margin_m) or margin_m < 0:
        raise ValueError(f"margin_m must be >= 0 metres, got {margin_m!r}")
    lo, hi = shape.bounds()
    ilo = np.floor((lo - margin_m) / pitch).astype(np.int64)
    ihi = np.ceil((hi + margin_m) / pitch).astype(np.int64)
    dims = tuple(int(d) for d in ihi - ilo + 1)
    if np.prod(dims, dtype=np.float64) > 5e8:
        raise ValueError(f"to_volume: grid of {dims} voxels is too large for pitch {pitch} m")
    axes = [(ilo[d] + np.arange(dims[d])) * pitch for d in range(3)]
    occ = np.empty(dims, dtype=bool)
    gy, gz = np.meshgrid(axes[1], axes[2], indexing="ij")
    yz = np.column_stack([gy.ravel(), gz.ravel()])
    # One x-slab at a time keeps memory at O(ny*nz) for large grids.
    for i, x in enumerate(axes[0]):
        pts = np.column_stack([np.full(len(yz), x), yz])
        occ[i] = shape.contains(pts).reshape(dims[1], dims[2])
    return Volume(occ, ilo * pitch, pitch)


# --- named figures -----------------------------------------------------------------

def ball(radius_m: float = 0.2, center=(0.0, 0.0, 0.0)) -> Ball:
    """A solid ball (Betti numbers (1, 0, 0); its skeleton is one voxel)."""
    return Ball(center, radius_m)


def torus(major_m: float = 0.3, minor_m: float = 0.08, center=(0.0, 0.0, 0.0),
          axis=(0.0, 0.0, 1.0)) -> Torus:
    """A solid torus (Betti numbers (1, 1, 0); its skeleton is one loop)."""
    return Torus(center, major_m, minor_m, axis)


def stick_figure(joined_hands: bool = False, height_m: float = 1.7,
                 limb_radius_m: float = 0.035) -> Union:
    """A standing capsule person: head ball, torso capsule, two arms, two legs.

    Feet on z = 0, centred at the origin, facing -Y, the person's left = +X.
    Arms hang in an A pose clear of the torso, so the skeleton is a tree with
    5 ends (head, hands, feet; paper Fig. 5a). With ``joined_hands=True`` both
    forearms reach forward and the hands meet in front of the chest, closing
    exactly one loop (torso - arm - hands - arm).

    Parameters
    ----------
    joined_hands : bool
        Bring both hands together in front of the body.
    height_m : float
        Overall height (top of the head), metres; all lengths scale with it.
    limb_radius_m : float
        Forearm radius in metres at ``height_m = 1.7`` (default 3.5 cm: forearms
        3-4 voxels across at 2 cm). Other radii are fixed multiples of it.

    Returns
    -------
    Union
        The figure; pass it to :func:`to_volume`.
    """
    height_m = _positive(height_m, "height_m")
    limb_radius_m = _positive(limb_radius_m, "limb_radius_m")
    s = height_m / 1.7
    r_fore = limb_radius_m * s
    r_upper = 1.3 * r_fore
    r_thigh = 1.8 * r_fore
    r_shin = 1.45 * r_fore
    r_torso = 0.13 * s
    r_head = 0.11 * s

    def P(x, y, z):
        return np.array([x, y, z]) * s

    head = Ball(P(0, 0, 1.7) - [0, 0, r_head], r_head)
    torso = Capsule(P(0, 0, 0.98), P(0, 0, 1.40), r_torso)
    parts = [head, torso]
    for side in (+1, -1):
        shoulder = P(side * 0.15, 0, 1.38)
        hip = P(side * 0.09, 0, 0.95)
        knee = P(side * 0.12, 0, 0.52)
        ankle = np.array([side * 0.13 * s, 0.0, r_shin])  # sole touches z = 0
        parts += [Capsule(hip, knee, r_thigh), Capsule(knee, ankle, r_shin)]
        if joined_hands:
            elbow = P(side * 0.30, -0.18, 1.16)
            hand = P(side * 0.035, -0.44, 1.16)
        else:
            elbow = P(side * 0.34, 0, 1.13)
            hand = P(side * 0.45, 0, 0.89)
        parts += [Capsule(shoulder, elbow, r_upper), Capsule(elbow, hand, r_fore)]
    return Union(tuple(parts))

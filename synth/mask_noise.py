"""Segmentation noise on rendered silhouettes: masks as a studio's background subtraction gives them.

The paper's silhouettes come from background subtraction in a blue studio (section
2.1), and that is never clean: a camera's threshold puts the boundary a pixel in or
out, sensor noise flips isolated pixels, skin that matches the background punches
small holes, and the shadow the person casts on the floor next to the feet is taken
for foreground. A rendered mask is exact, so a capture pipeline tested only on
rendered masks is tested on data no studio produces. :func:`add_mask_noise` adds
those four effects, seeded, in this order:

1. **shadow** - the floor within ``shadow_radius_m`` of the feet's footprint (skin
   within ``shadow_height_m`` of the floor, dropped vertically) becomes foreground in
   every view it is seen from: it is a real region on the floor, so the views agree
   and the hull grows a thin slab there, as a real one does;
2. **boundary** - every camera's silhouette is dilated or eroded by ``boundary_px``
   pixels (disc structuring element); dilate or erode is drawn once per camera from
   the seed and holds for the whole capture (a camera's threshold is biased, not
   each frame's);
3. **holes** - ``holes`` discs of ``hole_radius_px`` centred on foreground pixels are
   cleared;
4. **speckle** - ``speckle_fraction`` of the image's pixels, drawn uniformly, are
   flipped (background to foreground and foreground to background).

:func:`noise_for_level` turns one number into these settings (level 0 = clean;
:data:`DEFAULT_LEVEL` is what ``synth render --mask-noise`` uses without a value).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

__all__ = ["MaskNoise", "DEFAULT_LEVEL", "noise_for_level", "add_mask_noise", "shadow_mask",
           "boundary_signs"]

#: The level ``synth render --mask-noise`` uses when no level is given: the noise
#: described for held-out captures in docs/synth-rendering.md (1 px boundary,
#: 0.2 % speckle), and the level the noisy-mask benchmark renders with.
DEFAULT_LEVEL = 1.0


@dataclass(frozen=True)
class MaskNoise:
    """Settings of :func:`add_mask_noise`; zero turns a component off.

    The level-1 values are a description of a studio's background subtraction
    (a 1 px boundary error and 0.2 % speckle, docs/synth-rendering.md), chosen, not
    fitted to any data.

    Attributes
    ----------
    boundary_px : int
        Pixels every camera's boundary moves, in or out (drawn per camera).
    speckle_fraction : float
        Share of each image's pixels flipped (0.002 = 0.2 %).
    holes : int
        Holes per view.
    hole_radius_px : int
        Radius of a hole, pixels (2 px is about 1 cm at 3.5 m in ``studio8``).
    shadow_radius_m : float
        How far the shadow reaches beyond the feet's footprint on the floor, metres.
    shadow_height_m : float
        Skin up to this height above the floor casts the shadow (the soles), metres.
    floor_z_m : float
        Height of the floor plane, metres (``synth`` bodies stand on z = 0).
    level : float or None
        The level these settings were made for (:func:`noise_for_level`), else None.
    """

    boundary_px: int = 0
    speckle_fraction: float = 0.0
    holes: int = 0
    hole_radius_px: int = 0
    shadow_radius_m: float = 0.0
    shadow_height_m: float = 0.03
    floor_z_m: float = 0.0
    level: float | None = None

    def __post_init__(self):
        for name in ("boundary_px", "holes", "hole_radius_px"):
            v = getattr(self, name)
            if int(v) != v or v < 0:
                raise ValueError(f"mask noise: {name}: expected a non-negative integer, got {v!r}")
        if not 0.0 <= self.speckle_fraction <= 1.0:
            raise ValueError(f"mask noise: speckle_fraction: expected 0..1, got {self.speckle_fraction!r}")
        if not (self.shadow_radius_m >= 0 and self.shadow_height_m >= 0):
            raise ValueError("mask noise: shadow_radius_m and shadow_height_m must be >= 0 metres")

    @property
    def clean(self) -> bool:
        """True when no component is on."""
        return not (self.boundary_px or self.speckle_fraction or (self.holes and self.hole_radius_px)
                    or self.shadow_radius_m)

    def to_dict(self) -> dict:
        return asdict(self)


def noise_for_level(level: float) -> MaskNoise:
    """The settings of one noise level (docs/synth-rendering.md, *Mask noise*).

    Level ``L`` moves the boundary by ``round(L)`` px, flips ``0.2 L`` % of the pixels,
    cuts ``round(2 L)`` holes of 2 px radius per view and casts a shadow ``4 L`` cm
    beyond the feet. Level 0 is clean.

    Parameters
    ----------
    level : float
        >= 0.

    Returns
    -------
    MaskNoise
    """
    level = float(level)
    if not np.isfinite(level) or level < 0:
        raise ValueError(f"--mask-noise: expected a level >= 0, got {level!r}")
    if level == 0:
        return MaskNoise(level=0.0)
    return MaskNoise(boundary_px=int(round(level)), speckle_fraction=0.002 * level,
                     holes=int(round(2 * level)), hole_radius_px=2,
                     shadow_radius_m=0.04 * level, level=level)


def _disc(radius: int) -> np.ndarray:
    r = int(radius)
    y, x = np.mgrid[-r:r + 1, -r:r + 1]
    return x * x + y * y <= r * r


def boundary_signs(n_cameras: int, seed: int) -> np.ndarray:
    """+1 (dilate) or -1 (erode) per camera, fixed for a capture by ``seed``."""
    rng = np.random.default_rng([int(seed), 0x5eed])
    return rng.choice(np.array([-1, 1]), size=int(n_cameras))


def shadow_mask(camera, skin_vertices, noise: MaskNoise) -> np.ndarray:
    """Pixels of one camera that see the floor shadow next to the feet.

    Parameters
    ----------
    camera : volcap.hull.cameras.Camera
    skin_vertices : (n, 3) array_like
        The posed skin, world metres.
    noise : MaskNoise
        ``shadow_radius_m``, ``shadow_height_m``, ``floor_z_m``.

    Returns
    -------
    (height, width) bool ndarray
        True where the pixel centre's ray meets the floor within ``shadow_radius_m``
        of the footprint (all False when no skin is within ``shadow_height_m`` of the
        floor, e.g. in a jump).
    """
    h, w = int(camera.height), int(camera.width)
    out = np.zeros((h, w), bool)
    v = np.asarray(skin_vertices, float).reshape(-1, 3)
    r = float(noise.shadow_radius_m)
    foot = v[v[:, 2] <= noise.floor_z_m + noise.shadow_height_m, :2]
    if r <= 0 or len(foot) == 0:
        return out
    # the shadow's outline lies within r of the footprint: its pixel box bounds the search
    ang = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    ring = (foot[:, None, :] + r * np.c_[np.cos(ang), np.sin(ang)][None]).reshape(-1, 2)
    pts = np.c_[np.vstack([foot, ring]), np.full(len(foot) * 17, noise.floor_z_m)]
    uv = camera.project(pts)
    uv = uv[np.all(np.isfinite(uv), axis=1)]
    if len(uv) == 0:
        return out
    c0, r0 = np.maximum(np.floor(uv.min(0)).astype(int) - 1, 0)
    c1, r1 = np.minimum(np.ceil(uv.max(0)).astype(int) + 1, [w - 1, h - 1])
    if c1 < c0 or r1 < r0:
        return out
    rows, cols = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    origin, d = camera.rays(np.c_[cols.ravel(), rows.ravel()].astype(float))
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (noise.floor_z_m - origin[:, 2]) / d[:, 2]
    hit = np.isfinite(s) & (s > 0)
    xy = origin[:, :2] + s[:, None] * d[:, :2]
    dist = np.full(len(s), np.inf)
    if hit.any():
        dist[hit] = cKDTree(foot).query(xy[hit], distance_upper_bound=r)[0]
    out[rows.ravel(), cols.ravel()] = dist <= r
    return out


def add_mask_noise(masks: Sequence[np.ndarray], cameras, noise: MaskNoise, *, seed: int,
                   frame: int, skin_vertices=None) -> list[np.ndarray]:
    """The silhouettes with segmentation noise (module docstring), one per camera.

    Parameters
    ----------
    masks : sequence of (H, W) bool ndarray
        Clean silhouettes, rig order.
    cameras : sequence of volcap.hull.cameras.Camera
        The rig (only needed for the shadow).
    noise : MaskNoise
    seed : int
        Capture seed: the same seed, frame and masks give the same output.
    frame : int
        Frame number; each frame and camera draws its own noise.
    skin_vertices : (n, 3) array_like, optional
        Posed skin; without it no shadow is cast.

    Returns
    -------
    list of (H, W) bool ndarray
        New arrays; ``masks`` are not modified. A clean ``noise`` returns copies.

    References
    ----------
    Paper section 2.1 (silhouettes by background subtraction in a blue studio).
    """
    cams = list(cameras)
    if len(cams) != len(masks):
        raise ValueError(f"mask noise: {len(masks)} masks for {len(cams)} cameras")
    signs = boundary_signs(len(cams), seed)
    out = []
    for i, (m, cam) in enumerate(zip(masks, cams)):
        m = np.array(m, dtype=bool, copy=True)
        if noise.clean:
            out.append(m)
            continue
        rng = np.random.default_rng([int(seed), int(frame), i])
        if noise.shadow_radius_m > 0 and skin_vertices is not None:
            m |= shadow_mask(cam, skin_vertices, noise)
        if noise.boundary_px:
            op = ndimage.binary_dilation if signs[i] > 0 else ndimage.binary_erosion
            m = op(m, structure=_disc(noise.boundary_px))
        if noise.holes and noise.hole_radius_px:
            fg = np.flatnonzero(m)
            if len(fg):
                seeds = np.zeros(m.size, bool)
                seeds[rng.choice(fg, size=min(noise.holes, len(fg)), replace=False)] = True
                m &= ~ndimage.binary_dilation(seeds.reshape(m.shape),
                                              structure=_disc(noise.hole_radius_px))
        n_flip = int(round(noise.speckle_fraction * m.size))
        if n_flip:
            flat = m.reshape(-1)
            idx = rng.choice(m.size, size=n_flip, replace=False)
            flat[idx] = ~flat[idx]
        out.append(m)
    return out

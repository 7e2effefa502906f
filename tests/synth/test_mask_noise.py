"""Segmentation noise: each component measured on a hand-made mask, seeded, clean at level 0."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from synth.mask_noise import (DEFAULT_LEVEL, MaskNoise, add_mask_noise, boundary_signs,
                              noise_for_level, shadow_mask)
from volcap.hull.cameras import Camera

H, W = 120, 160


def camera(name="c0", eye=(2.0, 0.0, 1.5)):
    return Camera.look_at(name, eye, (0.0, 0.0, 0.3), fx=150.0, width=W, height=H)


def blob():
    m = np.zeros((H, W), bool)
    m[30:90, 50:110] = True
    m[50:70, 20:140] = True
    return m


def test_level_zero_is_clean_and_leaves_the_masks_unchanged():
    masks = [blob(), blob()[::-1].copy()]
    noise = noise_for_level(0)
    assert noise.clean
    out = add_mask_noise(masks, [camera(), camera("c1")], noise, seed=3, frame=0)
    for a, b in zip(out, masks):
        np.testing.assert_array_equal(a, b)
        assert a is not b


def test_default_level_settings_are_the_documented_ones():
    n = noise_for_level(DEFAULT_LEVEL)
    assert (n.boundary_px, n.speckle_fraction, n.holes, n.hole_radius_px) == (1, 0.002, 2, 2)
    assert n.shadow_radius_m == pytest.approx(0.04)
    assert noise_for_level(2).speckle_fraction == pytest.approx(0.004)
    with pytest.raises(ValueError, match="mask-noise"):
        noise_for_level(-1)


def test_boundary_moves_by_exactly_one_pixel_in_or_out_per_camera():
    cams = [camera(f"c{i}") for i in range(8)]
    masks = [blob() for _ in cams]
    out = add_mask_noise(masks, cams, MaskNoise(boundary_px=1), seed=5, frame=0)
    signs = boundary_signs(8, 5)
    assert set(signs) == {-1, 1}  # this seed draws both
    cross = ndimage.generate_binary_structure(2, 1)
    for m, o, s in zip(masks, out, signs):
        expect = ndimage.binary_dilation(m, cross) if s > 0 else ndimage.binary_erosion(m, cross)
        np.testing.assert_array_equal(o, expect)
        # every changed pixel is one step from the old boundary
        changed = o ^ m
        assert changed.any()
        edge = m ^ ndimage.binary_erosion(m, cross) if s < 0 else ndimage.binary_dilation(m, cross) ^ m
        np.testing.assert_array_equal(changed, edge)
    # the sign is the camera's, not the frame's
    again = add_mask_noise(masks, cams, MaskNoise(boundary_px=1), seed=5, frame=7)
    for a, b in zip(out, again):
        np.testing.assert_array_equal(a, b)


def test_speckle_flips_the_stated_fraction_of_pixels_both_ways():
    m = blob()
    (o,) = add_mask_noise([m], [camera()], MaskNoise(speckle_fraction=0.002), seed=1, frame=0)
    flipped = o ^ m
    assert flipped.sum() == round(0.002 * H * W)
    assert (flipped & m).any() and (flipped & ~m).any()


def test_holes_are_discs_inside_the_silhouette():
    m = np.zeros((H, W), bool)
    m[10:110, 10:150] = True
    (o,) = add_mask_noise([m], [camera()], MaskNoise(holes=2, hole_radius_px=2), seed=2, frame=0)
    assert not (o & ~m).any()
    lost = m & ~o
    lab, n = ndimage.label(lost)
    assert 1 <= n <= 2
    # a radius-2 disc has 13 pixels; two may overlap or be cut at the edge
    assert 5 <= lost.sum() <= 26


def test_same_seed_same_noise_other_seed_or_frame_other_noise():
    cams = [camera("a"), camera("b", eye=(0.0, 2.0, 1.5))]
    masks = [blob(), blob()]
    noise = noise_for_level(1)
    a = add_mask_noise(masks, cams, noise, seed=11, frame=4)
    b = add_mask_noise(masks, cams, noise, seed=11, frame=4)
    c = add_mask_noise(masks, cams, noise, seed=12, frame=4)
    d = add_mask_noise(masks, cams, noise, seed=11, frame=5)
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    assert any((x != y).any() for x, y in zip(a, c))
    assert any((x != y).any() for x, y in zip(a, d))


def test_shadow_is_the_floor_near_the_feet():
    cam = camera(eye=(2.0, 0.0, 2.0))
    # a 10 cm x 4 cm sole on the floor at the origin and a knee far above
    xs, ys = np.meshgrid(np.linspace(-0.05, 0.05, 11), np.linspace(-0.02, 0.02, 5))
    sole = np.c_[xs.ravel(), ys.ravel(), np.zeros(xs.size)]
    skin = np.vstack([sole, [[0.0, 0.0, 0.5]]])
    noise = MaskNoise(shadow_radius_m=0.04)
    sh = shadow_mask(cam, skin, noise)
    assert sh.any()
    rows, cols = np.nonzero(sh)
    o, d = cam.rays(np.c_[cols, rows].astype(float))
    floor = o + ((0.0 - o[:, 2]) / d[:, 2])[:, None] * d
    dx = np.maximum(np.abs(floor[:, 0]) - 0.05, 0)
    dy = np.maximum(np.abs(floor[:, 1]) - 0.02, 0)
    assert np.hypot(dx, dy).max() <= 0.04 + 1e-9
    # a floor point 3 cm beyond the sole's end is in the shadow, one at 6 cm is not
    for x, inside in ((0.08, True), (0.11, False)):
        r, c, seen = cam.pixel_index(np.array([[x, 0.0, 0.0]]))
        assert seen[0] and sh[r[0], c[0]] == inside
    lifted = skin + [0.0, 0.0, 0.2]  # in the air: no shadow
    assert not shadow_mask(cam, lifted, noise).any()
    (o,) = add_mask_noise([np.zeros((H, W), bool)], [cam], noise, seed=0, frame=0,
                          skin_vertices=skin)
    np.testing.assert_array_equal(o, sh)

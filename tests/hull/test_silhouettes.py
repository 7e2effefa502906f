"""Mask files, hue-aware background subtraction, 2-D cleanup."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from PIL import Image

from volcap.hull.silhouettes import (clean_mask, read_image, read_mask, rgb_to_hsv,
                                     subtract_background, write_image, write_mask)

BLUE = (40, 70, 200)  # the studio's blue curtain and floor (section 3.1)
SKIN = (224, 172, 140)
GREY_SHIRT = (150, 150, 155)
BLACK_HAIR = (25, 20, 18)
WHITE_SHIRT = (240, 240, 240)


def plate(h=60, w=80, colour=BLUE, noise=4, seed=0):
    rng = np.random.default_rng(seed)
    img = np.empty((h, w, 3), np.int16)
    img[:] = colour
    img += rng.integers(-noise, noise + 1, img.shape)
    return np.clip(img, 0, 255).astype(np.uint8)


def test_mask_round_trip(tmp_path):
    rng = np.random.default_rng(1)
    m = rng.random((37, 53)) < 0.4
    write_mask(tmp_path / "m.png", m)
    back = read_mask(tmp_path / "m.png")
    assert back.dtype == bool and np.array_equal(back, m)
    # The file is 0/255 8-bit grey.
    a = np.asarray(Image.open(tmp_path / "m.png"))
    assert a.dtype == np.uint8 and set(np.unique(a)) <= {0, 255}


def test_read_mask_variants(tmp_path):
    m = np.zeros((4, 5), bool)
    m[1:3, 2:4] = True
    Image.fromarray(m).convert("1").save(tmp_path / "bit.png")
    assert np.array_equal(read_mask(tmp_path / "bit.png"), m)
    Image.fromarray((m * 255).astype(np.uint8), "L").save(tmp_path / "grey.png")
    assert np.array_equal(read_mask(tmp_path / "grey.png"), m)


def test_read_mask_errors(tmp_path):
    (tmp_path / "junk.png").write_bytes(b"not a png at all")
    with pytest.raises(ValueError, match=r"junk\.png: not a readable image"):
        read_mask(tmp_path / "junk.png")
    Image.fromarray(np.zeros((4, 4, 3), np.uint8), "RGB").save(tmp_path / "rgb.png")
    with pytest.raises(ValueError, match=r"rgb\.png: expected a single-channel mask"):
        read_mask(tmp_path / "rgb.png")
    with pytest.raises(FileNotFoundError):
        read_mask(tmp_path / "missing.png")
    with pytest.raises(ValueError, match="2-D"):
        write_mask(tmp_path / "x.png", np.zeros((2, 2, 2)))


def test_image_round_trip(tmp_path):
    img = plate()
    write_image(tmp_path / "i.png", img)
    assert np.array_equal(read_image(tmp_path / "i.png"), img)
    with pytest.raises(ValueError, match="uint8"):
        write_image(tmp_path / "j.png", img.astype(np.float32))


def test_rgb_to_hsv_known_values():
    h, s, v = rgb_to_hsv(np.array([[[255, 0, 0], [0, 255, 0], [0, 0, 255], [128, 128, 128],
                                     [255, 255, 0]]], np.uint8))
    np.testing.assert_allclose(h[0], [0, 120, 240, 0, 60], atol=1e-4)
    np.testing.assert_allclose(s[0], [1, 1, 1, 0, 1], atol=1e-6)
    np.testing.assert_allclose(v[0, 3], 128 / 255, atol=1e-6)


def scene():
    """Blue plate; a person (skin face, grey shirt, black hair, white sleeve); a shadow."""
    bg = plate()
    img = bg.copy()
    truth = np.zeros(bg.shape[:2], bool)
    regions = [((10, 20), (30, 40), SKIN), ((20, 40), (25, 50), GREY_SHIRT),
               ((5, 10), (30, 40), BLACK_HAIR), ((40, 55), (30, 36), WHITE_SHIRT)]
    rng = np.random.default_rng(3)
    for (r0, r1), (c0, c1), colour in regions:
        img[r0:r1, c0:c1] = np.clip(np.array(colour) + rng.integers(-4, 5, (r1 - r0, c1 - c0, 3)), 0, 255)
        truth[r0:r1, c0:c1] = True
    # A cast shadow on the floor: the same blue at 45 % brightness, not foreground.
    shadow = np.zeros_like(truth)
    shadow[45:58, 45:75] = True
    img[shadow] = (bg[shadow] * 0.45).astype(np.uint8)
    return img, bg, truth, shadow


def test_background_subtraction_recovers_person_not_shadow():
    img, bg, truth, shadow = scene()
    fg = subtract_background(img, bg)
    assert np.array_equal(fg, truth)
    assert not fg[shadow].any()


def test_hue_alone_and_brightness_alone():
    bg = plate()
    img = bg.copy()
    # A red patch at the background's brightness and saturation: only hue differs.
    img[5:15, 5:15] = (200, 60, 40)
    # A deep shadow (20 % brightness) is too dark to be a shadow: foreground.
    img[30:40, 5:15] = (bg[30:40, 5:15] * 0.2).astype(np.uint8)
    fg = subtract_background(img, bg)
    assert fg[5:15, 5:15].all() and fg[30:40, 5:15].all()
    assert fg.sum() == 200
    # shadow=1.0: no darkening is explained as a shadow.
    img2 = bg.copy()
    img2[30:40, 5:15] = (bg[30:40, 5:15] * 0.6).astype(np.uint8)
    assert not subtract_background(img2, bg).any()
    assert subtract_background(img2, bg, shadow=1.0)[30:40, 5:15].all()


def test_background_subtraction_on_grey_background():
    # Unsaturated plate: hue is meaningless, saturation / brightness decide.
    bg = plate(colour=(120, 120, 120))
    img = bg.copy()
    img[10:20, 10:20] = SKIN
    img[30:40, 10:20] = (bg[30:40, 10:20] * 0.6).astype(np.uint8)  # shadow
    img[30:40, 40:50] = WHITE_SHIRT
    fg = subtract_background(img, bg)
    truth = np.zeros(bg.shape[:2], bool)
    truth[10:20, 10:20] = truth[30:40, 40:50] = True
    assert np.array_equal(fg, truth)


def test_background_subtraction_shape_errors():
    with pytest.raises(ValueError, match=r"\(H, W, 3\)"):
        subtract_background(np.zeros((4, 4, 3), np.uint8), np.zeros((4, 5, 3), np.uint8))


def test_clean_mask():
    m = np.zeros((40, 40), bool)
    m[5:30, 5:30] = True
    m[10:13, 10:13] = False  # 9 px hole: filled
    m[15:25, 15:25] = False  # 100 px hole: kept
    m[35, 35] = True  # 1 px speck: removed
    m[33:38, 0:5] = True  # 25 px blob: kept at min_blob_px=20
    m[0:3, 36:40] = False
    out = clean_mask(m, min_blob_px=20, max_hole_px=50)
    exp = m.copy()
    exp[10:13, 10:13] = True
    exp[35, 35] = False
    assert np.array_equal(out, exp)
    # Background touching the border is never a hole.
    ring = np.ones((10, 10), bool)
    ring[0, 4:6] = False
    assert np.array_equal(clean_mask(ring, 0, 100), ring)


@settings(max_examples=60, deadline=None)
@given(rgb=st.tuples(st.integers(0, 255), st.integers(0, 255), st.integers(0, 255)),
       scale=st.floats(0.45, 1.0))
def test_plate_and_its_shadows_are_background(rgb, scale):
    bg = np.empty((4, 4, 3), np.uint8)
    bg[:] = rgb
    img = bg.copy()
    img[:2] = np.floor(bg[:2] * scale).astype(np.uint8)
    assert not subtract_background(img, bg).any()


@settings(max_examples=60, deadline=None)
@given(hue=st.floats(0, 360), shift=st.floats(40, 180), sat=st.floats(0.5, 1.0),
       val=st.floats(0.4, 1.0))
def test_hue_change_is_foreground(hue, shift, sat, val):
    import colorsys

    def rgb(h):
        return np.round(np.array(colorsys.hsv_to_rgb((h % 360) / 360, sat, val)) * 255).astype(np.uint8)

    bg = np.broadcast_to(rgb(hue), (2, 2, 3)).copy()
    img = np.broadcast_to(rgb(hue + shift), (2, 2, 3)).copy()
    assert subtract_background(img, bg).all()


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2 ** 31), blob=st.integers(0, 30), hole=st.integers(0, 30))
def test_clean_mask_matches_scikit_image(seed, blob, hole):
    from skimage.morphology import remove_small_holes, remove_small_objects

    def small_objects(a, n):  # remove objects of fewer than n pixels (API changed in 0.26)
        try:
            return remove_small_objects(a, max_size=n - 1, connectivity=2)
        except TypeError:
            return remove_small_objects(a, min_size=n, connectivity=2)

    def small_holes(a, n):  # fill holes of at most n pixels
        try:
            return remove_small_holes(a, max_size=n, connectivity=1)
        except TypeError:
            return remove_small_holes(a, area_threshold=n + 1, connectivity=1)

    m = np.random.default_rng(seed).random((30, 40)) < 0.5
    got = clean_mask(m, min_blob_px=blob, max_hole_px=hole)
    ref = small_objects(m, blob) if blob > 0 else m.copy()
    if hole > 0:
        # scikit-image also fills background regions touching the border: exclude them.
        filled = small_holes(ref, hole)
        from scipy import ndimage as ndi
        lab, _ = ndi.label(~ref)
        border = np.unique(np.concatenate([lab[0], lab[-1], lab[:, 0], lab[:, -1]]))
        filled[np.isin(lab, border[border > 0])] = False
        ref = filled | ref
    assert np.array_equal(got, ref)

"""Rendering only the body's pixel box gives the pixels of a whole-view render.

Oracle: pyrender's own whole-view render and read-back (``OffscreenRenderer.render``)
in the same renderer, which is what every view went through before the box.
"""

from __future__ import annotations

import numpy as np
import pytest

from synth.body import load_body
from synth.render import Renderer
from synth.skinning import pose_body
from volcap.hull.cameras import studio8

POSE = {"LeftArm": (0.0, 0.0, 0.9), "RightForeArm": (0.0, 0.0, -1.2), "LeftUpLeg": (0.5, 0.0, 0.0)}


@pytest.fixture(scope="module")
def renderer():
    r = Renderer(studio8(), images=True)
    yield r
    r.close()


def whole_views(r, vertices, faces):
    """(masks, depths, colour) of every view through pyrender's whole-view read-back."""
    flags = r._pr.RenderFlags.DEPTH_ONLY | r._pr.RenderFlags.SKIP_CULL_FACES
    r._set_body(vertices, faces, shaded=False)
    r._show(body=True, studio=False)
    depths = []
    for i in range(len(r)):
        r._view(i)
        depths.append(np.array(r._render(flags=flags), copy=True))
    r._set_body(vertices, faces, shaded=True)
    r._show(body=True, studio=True)
    return [d > 0 for d in depths], depths, r._render_colour()


@pytest.mark.parametrize("root", [None, (1.4, 0.3, 0.0), (0.0, 3.2, 0.0)],
                         ids=["centre", "near_cameras", "outside_some_views"])
def test_box_render_equals_whole_view_render(renderer, root):
    posed = pose_body(load_body(), POSE, root_translation=root)
    v, f = posed.vertices, posed.faces
    masks = renderer.masks(v, f)
    depths = renderer.depths(v, f)
    images = renderer.images(v, f)
    ref_masks, ref_depths, ref_images = whole_views(renderer, v, f)
    boxes = [renderer._body_box(i, v) for i in range(len(renderer))]
    if root == (0.0, 3.2, 0.0):
        # the case the box path takes a short cut for: a view that cannot see the body
        assert any(b is None for b in boxes) or any(not m.any() for m in ref_masks)
    for i in range(len(renderer)):
        assert np.array_equal(masks[i], ref_masks[i]), i
        assert np.array_equal(depths[i], ref_depths[i]), i
        assert np.array_equal(images[i], ref_images[i]), i
        assert images[i].flags.writeable and images[i].base is None


def test_box_holds_every_covered_pixel(renderer):
    posed = pose_body(load_body(), POSE)
    for i, m in enumerate(renderer.masks(posed.vertices, posed.faces)):
        r0, r1, c0, c1 = renderer._body_box(i, posed.vertices)
        rows, cols = np.nonzero(m)
        assert rows.min() > r0 and rows.max() < r1 - 1 and cols.min() > c0 and cols.max() < c1 - 1


def test_shader_programs_are_compiled_once(renderer):
    posed = pose_body(load_body(), POSE)
    renderer.masks(posed.vertices, posed.faces)
    renderer.images(posed.vertices, posed.faces)
    cache = renderer._renderer._renderer._program_cache
    n = len(cache._programs)
    for _ in range(2):
        renderer.masks(posed.vertices + 0.01, posed.faces)
        renderer.images(posed.vertices + 0.01, posed.faces)
    assert len(cache._programs) == n and n <= 3

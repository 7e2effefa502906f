"""Offscreen rendering of a posed body into the views of a volcap camera rig.

The synthetic counterpart of the paper's 8-camera studio (section 2.1): a
binary silhouette per camera, and on request a colour image of a skin-coloured
body in front of the studio's blue floor and blue curtains, with a matching
background plate so that volcap's hue-aware background subtraction is exercised
on the same data.

Rendering goes through pyrender's ``OffscreenRenderer``. Notes that shaped this
module (all measured on Mesa's software rasterisers):

* ``PYOPENGL_PLATFORM`` must be set before the first OpenGL import, so it is set
  here at import time (OSMesa by default). Mesa's EGL also renders in software
  and is about 1.5x faster; choose it with ``PYOPENGL_PLATFORM=egl`` in the
  environment or ``Renderer(..., platform="egl")`` before anything imported
  OpenGL. OSMesa samples each pixel at its centre; EGL's multisampled depth is
  taken about 0.1 px left of the centre, which is why OSMesa stays the default.
* One ``OffscreenRenderer`` is reused for all views and frames: a second live
  renderer on the same scene fails with "Mesh is already bound to a context".
* A process that forks after it has used a GL context hangs in the child: worker
  pools must use the ``spawn`` start method (or fork before any rendering).
* OSMesa returns RGB without alpha; background colours must be floats.
* pyrender keys its shader programs by the current context, which under OSMesa is
  a new object on every call: each mesh of each view compiled a new program, and
  the context kept them (~3 MB per 8-view render; a 6,000-pose ``mgdb generate``
  run got a worker OOM-killed at 12 GB). :class:`_ProgramCache` keys them by
  shaders and defines only; the process then stays at the same size over 640
  renders. The context is still replaced every :data:`RENEW_AFTER_RENDERS` renders.
* Only the body's pixel box (:meth:`Renderer._body_box`) is rendered and read back
  (scissor test), and colour views are that box pasted onto the background plate,
  rendered once: the pixels are those of a whole-view render (the scissor only
  drops fragments; there are no shadows or reflections), at a fraction of the
  cost (llvmpipe shades the full-screen studio for ~110 ms a view).
"""

from __future__ import annotations

import os
import sys

# Before any pyrender / PyOpenGL import anywhere in the process (see module notes).
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import numpy as np

from .studio import light_pose, studio_meshes, vertex_normals

# pyrender 0.1.45 still uses ``np.infty`` (removed in NumPy 2.0), which breaks
# ``Scene.bounds`` and ``Mesh.bounds``; this is the one place the alias is restored.
if not hasattr(np, "infty"):
    np.infty = np.inf

__all__ = ["Renderer", "RENEW_AFTER_RENDERS", "BOX_MARGIN_PX", "opencv_to_opengl_pose", "intrinsics_for", "SKIN_RGB",
           "FLOOR_RGB", "CURTAIN_RGB", "ZNEAR_M", "ZFAR_M"]

# Colours are linear RGB; pyrender's shader converts to sRGB (gamma ~2.2), which
# desaturates, so the linear values are more saturated than the rendered pixels
# (skin renders at HSV saturation ~0.45, the blue studio at ~0.6).
#: Default body colour: a skin tone (renders about (230, 170, 130)).
SKIN_RGB = (0.80, 0.40, 0.22)
#: The paper's studio: blue floor and blue curtains (section 2.1, Fig. 1).
FLOOR_RGB = (0.06, 0.12, 0.50)
CURTAIN_RGB = (0.04, 0.08, 0.40)
#: Clipping planes of every view (metres); the studio is a few metres across.
ZNEAR_M = 0.05
ZFAR_M = 50.0
#: Renders (one camera view each) after which the OpenGL context is replaced.
RENEW_AFTER_RENDERS = 400
#: Pixels added on every side of the projected vertices' box that is rendered: the
#: GPU projects float32 vertices, far less than a pixel from the float64 projection.
BOX_MARGIN_PX = 2

# OpenCV camera axes (x right, y down, z forward) to OpenGL's (x right, y up, z back).
_CV_TO_GL = np.diag([1.0, -1.0, -1.0])


def opencv_to_opengl_pose(R, t) -> np.ndarray:
    """Camera-to-world pose (4x4) of an OpenGL camera equal to an OpenCV one.

    Parameters
    ----------
    R : (3, 3) array_like
        World-to-camera rotation, OpenCV convention ``x_cam = R @ X + t`` with the
        camera looking down +Z, +X right and +Y down in the image.
    t : (3,) array_like
        World-to-camera translation (metres).

    Returns
    -------
    (4, 4) ndarray
        Pose of the camera in the world for pyrender/OpenGL, whose camera looks
        down -Z with +Y up: columns are the OpenGL camera axes in world
        coordinates, last column the camera centre ``-R.T @ t``.
    """
    R = np.asarray(R, dtype=np.float64).reshape(3, 3)
    t = np.asarray(t, dtype=np.float64).reshape(3)
    pose = np.eye(4)
    pose[:3, :3] = R.T @ _CV_TO_GL
    pose[:3, 3] = -R.T @ t
    return pose


def intrinsics_for(camera) -> tuple[float, float, float, float]:
    """``(fx, fy, cx, cy)`` for pyrender's ``IntrinsicsCamera`` from a volcap camera.

    OpenCV puts pixel centres at integer coordinates; OpenGL rasterises (and
    OSMesa samples) at pixel centres ``+0.5``. Shifting the principal point by half
    a pixel makes pixel ``(row v, column u)`` sample exactly the ray that
    ``Camera.project`` maps to ``(u, v)``.

    Raises
    ------
    ValueError
        If the camera has lens distortion or skew, which a pinhole OpenGL
        projection cannot reproduce.
    """
    K = np.asarray(camera.K, dtype=np.float64)
    dist = np.asarray(getattr(camera, "dist", np.zeros(5)), dtype=np.float64)
    name = getattr(camera, "name", "?")
    if np.any(dist != 0):
        raise ValueError(f"camera {name}: dist: synthetic rendering needs zero lens "
                         f"distortion, got {dist.tolist()}")
    if K[0, 1] != 0:
        raise ValueError(f"camera {name}: K: skew {K[0, 1]} is not supported by the renderer")
    return float(K[0, 0]), float(K[1, 1]), float(K[0, 2]) + 0.5, float(K[1, 2]) + 0.5


def _select_platform(platform: str | None) -> None:
    if platform is None:
        return
    if platform not in ("osmesa", "egl"):
        raise ValueError(f"platform: expected 'osmesa' or 'egl', got {platform!r}")
    current = os.environ.get("PYOPENGL_PLATFORM")
    if "OpenGL" in sys.modules and current != platform:
        raise ValueError(f"platform: OpenGL is already loaded for {current!r} in this "
                         f"process; set PYOPENGL_PLATFORM={platform} before starting it")
    os.environ["PYOPENGL_PLATFORM"] = platform


class Renderer:
    """Render bodies into every camera of a rig with one reusable offscreen context.

    Parameters
    ----------
    rig : volcap.hull.cameras.Rig or sequence of cameras
        Cameras with ``K``, ``dist`` (must be zero), ``R``, ``t``, ``width``,
        ``height`` and ``name`` (OpenCV conventions).
    images : bool
        Also build the lit studio (floor, curtains, lights) for :meth:`images` and
        :meth:`backgrounds`. Masks never need it.
    platform : {None, "osmesa", "egl"}
        Force a PyOpenGL platform; only possible before OpenGL is first imported.
    studio_radius_m, curtain_height_m : float
        Size of the curtain ring around the studio centre (metres). The ring must
        enclose the cameras so that every view sees curtains behind the person.

    Notes
    -----
    Not thread-safe and not fork-safe: after the first render, use the ``spawn``
    start method for worker processes. Call :meth:`close` (or use ``with``).
    """

    def __init__(self, rig, *, images: bool = False, platform: str | None = None,
                 studio_radius_m: float | None = None, curtain_height_m: float = 3.5):
        _select_platform(platform)
        import pyrender  # heavy; after the platform is fixed
        from OpenGL import GL

        self._pr = pyrender
        self._gl = GL
        self.cameras = list(rig)
        if not self.cameras:
            raise ValueError("rig: no cameras")
        self._intrinsics = [intrinsics_for(c) for c in self.cameras]
        self._poses = [opencv_to_opengl_pose(c.R, c.t) for c in self.cameras]
        self._pr_cameras = [pyrender.IntrinsicsCamera(fx, fy, cx, cy, znear=ZNEAR_M, zfar=ZFAR_M)
                            for fx, fy, cx, cy in self._intrinsics]
        self.with_images = bool(images)
        w, h = int(self.cameras[0].width), int(self.cameras[0].height)
        self._renderer = pyrender.OffscreenRenderer(w, h)
        self._n_renders = 0
        self._plates = None
        # OSMesa draws into the context's own buffer, which the box path reads; EGL
        # renders into pyrender's multisampled framebuffers and keeps pyrender's path
        self._boxed = not self._renderer._platform.supports_framebuffers()
        self._scene = pyrender.Scene(bg_color=(0.0, 0.0, 0.0), ambient_light=(0.35, 0.35, 0.35))
        self._cam_node = self._scene.add(self._pr_cameras[0], pose=self._poses[0])
        self._body_node = None
        self._body_key = None
        self._studio = []
        if self.with_images:
            centres = np.array([-np.asarray(c.R).T @ np.asarray(c.t) for c in self.cameras])
            reach = float(np.max(np.hypot(centres[:, 0], centres[:, 1])))
            radius = studio_radius_m or max(reach + 1.0, 3.0)
            for m in studio_meshes(pyrender, radius, max(curtain_height_m, centres[:, 2].max() + 1.0),
                                   floor_rgb=FLOOR_RGB, curtain_rgb=CURTAIN_RGB):
                self._studio.append(self._scene.add(m))
            # Two soft key lights from above plus ambient: simple, shadow-free shading.
            for direction in ((0.4, -0.6, -1.0), (-0.5, 0.5, -0.8)):
                self._scene.add(pyrender.DirectionalLight(color=np.ones(3), intensity=1.6),
                                pose=light_pose(direction))

    # -- context management -------------------------------------------------------------
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self) -> None:
        """Release the OpenGL context (idempotent)."""
        if self._renderer is not None:
            self._renderer.delete()
            self._renderer = None

    def __len__(self) -> int:
        return len(self.cameras)

    def _context(self):
        """The offscreen renderer, replaced every :data:`RENEW_AFTER_RENDERS` renders."""
        if self._renderer is None:
            raise RuntimeError("renderer is closed")
        if self._n_renders >= RENEW_AFTER_RENDERS:
            # a fresh context gives back what OSMesa kept (module notes); the scene's
            # meshes are uploaded again on the next render
            w, h = self._renderer.viewport_width, self._renderer.viewport_height
            self._renderer.delete()
            self._renderer = self._pr.OffscreenRenderer(w, h)
            self._n_renders = 0
        self._n_renders += 1
        inner = self._renderer._renderer
        if not isinstance(inner._program_cache, _ProgramCache):
            inner._program_cache = _ProgramCache(self._pr)
        return self._renderer

    def _render(self, **kwargs):
        return self._context().render(self._scene, **kwargs)

    def _draw(self, flags, box) -> None:
        """Render the current view into the context's own buffer, only inside ``box``.

        The part of ``pyrender.OffscreenRenderer.render`` that draws, with the scissor
        test on ``box``: every pixel inside comes out as in a whole-view render
        (the scissor is a per-fragment test after shading); nothing is read back.
        OSMesa only (``self._boxed``).
        """
        r = self._context()
        if (r._platform.viewport_width, r._platform.viewport_height) != (r.viewport_width,
                                                                         r.viewport_height):
            r.delete()      # a view of another size: OSMesa needs a new buffer
            r._create()
        r._platform.make_current()
        inner = r._renderer
        inner.viewport_width, inner.viewport_height = r.viewport_width, r.viewport_height
        inner.point_size = r.point_size
        gl = self._gl
        r0, r1, c0, c1 = box
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(c0, r.viewport_height - r1, c1 - c0, r1 - r0)
        try:
            inner.render(self._scene, flags)
        finally:
            gl.glDisable(gl.GL_SCISSOR_TEST)

    def _read(self, box, colour: bool) -> np.ndarray:
        """Rows ``r0:r1``, columns ``c0:c1`` of the drawn view, top row first.

        ``colour``: (h, w, 3) uint8 RGB; else the (h, w) float32 depth buffer
        (window depth in 0..1, 1 = nothing drawn), as pyrender reads them.
        """
        gl = self._gl
        r0, r1, c0, c1 = box
        height = self._renderer.viewport_height
        gl.glBindFramebuffer(gl.GL_READ_FRAMEBUFFER, 0)
        gl.glReadBuffer(gl.GL_FRONT)
        if colour:
            buf = gl.glReadPixels(c0, height - r1, c1 - c0, r1 - r0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
            im = np.frombuffer(buf, dtype=np.uint8).reshape(r1 - r0, c1 - c0, 3)
        else:
            buf = gl.glReadPixels(c0, height - r1, c1 - c0, r1 - r0, gl.GL_DEPTH_COMPONENT,
                                  gl.GL_FLOAT)
            im = np.frombuffer(buf, dtype=np.float32).reshape(r1 - r0, c1 - c0)
        return im[::-1]

    def _body_box(self, i: int, vertices: np.ndarray):
        """Pixel box ``(r0, r1, c0, c1)`` (end-exclusive) holding every pixel the body can cover.

        The box of the projected vertices grown by :data:`BOX_MARGIN_PX`, clipped to
        the image; the whole image when a vertex is near or behind the camera plane
        (the near plane clips there); None when the body is outside the image.
        """
        cam = self.cameras[i]
        w, h = int(cam.width), int(cam.height)
        pc = cam.to_camera(vertices)
        z = pc[:, 2]
        if len(z) == 0 or not (z.min() > 2.0 * ZNEAR_M):
            return (0, h, 0, w)
        K = cam.K
        u = K[0, 0] * pc[:, 0] / z + K[0, 2]
        v = K[1, 1] * pc[:, 1] / z + K[1, 2]
        c0 = max(int(np.floor(u.min())) - BOX_MARGIN_PX, 0)
        c1 = min(int(np.ceil(u.max())) + BOX_MARGIN_PX + 1, w)
        r0 = max(int(np.floor(v.min())) - BOX_MARGIN_PX, 0)
        r1 = min(int(np.ceil(v.max())) + BOX_MARGIN_PX + 1, h)
        if c0 >= c1 or r0 >= r1:
            return None
        return (r0, r1, c0, c1)

    # -- scene updates ------------------------------------------------------------------
    def _set_body(self, vertices, faces, vertex_colors=None, *, shaded: bool) -> None:
        v = np.asarray(vertices, dtype=np.float32)
        f = np.asarray(faces)
        if v.ndim != 2 or v.shape[1] != 3:
            raise ValueError(f"vertices: expected shape (n, 3), got {v.shape}")
        if f.ndim != 2 or f.shape[1] != 3:
            raise ValueError(f"faces: expected triangles of shape (m, 3), got {f.shape}")
        if len(f) and (f.min() < 0 or f.max() >= len(v)):
            raise ValueError(f"faces: vertex index out of range 0..{len(v) - 1}")
        # Reuse the uploaded mesh when the same body is rendered again (masks, then
        # colour images of one frame); a shaded mesh also serves depth-only renders.
        if self._body_node is not None and self._body_key is not None:
            kv, kf, kc, kshaded = self._body_key
            if ((kshaded or not shaded) and kc is vertex_colors and kv.shape == v.shape
                    and kf.shape == f.shape and np.array_equal(kv, v) and np.array_equal(kf, f)):
                return
        if self._body_node is not None:
            self._scene.remove_node(self._body_node)
            self._body_node = None
        kwargs = {}
        if shaded:
            kwargs["normals"] = vertex_normals(v, f).astype(np.float32)
            if vertex_colors is not None:
                col = np.asarray(vertex_colors, dtype=np.float32)
                if col.shape[0] != len(v):
                    raise ValueError(f"vertex_colors: expected {len(v)} rows, got {col.shape[0]}")
                if col.max() > 1.0:
                    col = col / 255.0
                if col.shape[1] == 3:
                    col = np.c_[col, np.ones(len(col), np.float32)]
                kwargs["color_0"] = col
                base = (1.0, 1.0, 1.0, 1.0)
            else:
                base = (*SKIN_RGB, 1.0)
            kwargs["material"] = self._pr.MetallicRoughnessMaterial(
                baseColorFactor=base, metallicFactor=0.0, roughnessFactor=0.9)
        prim = self._pr.Primitive(positions=v, indices=f.astype(np.uint32), mode=4, **kwargs)
        self._body_node = self._scene.add(self._pr.Mesh([prim], name="body"))
        self._body_key = (v.copy(), np.array(f, copy=True), vertex_colors, shaded)

    def _show(self, body: bool, studio: bool) -> None:
        if self._body_node is not None:
            self._body_node.mesh.is_visible = body
        for node in self._studio:
            node.mesh.is_visible = studio

    def _view(self, i: int) -> None:
        if self._renderer is None:
            raise RuntimeError("Renderer is closed")
        cam = self.cameras[i]
        self._renderer.viewport_width = int(cam.width)
        self._renderer.viewport_height = int(cam.height)
        self._cam_node.camera = self._pr_cameras[i]
        self._scene.set_pose(self._cam_node, self._poses[i])

    # -- outputs ------------------------------------------------------------------------
    def _raw_depths(self, vertices, faces):
        """Per camera: the body's pixel box and the window depth inside it (None: unseen)."""
        flags = self._pr.RenderFlags.DEPTH_ONLY | self._pr.RenderFlags.SKIP_CULL_FACES
        v = np.asarray(vertices, dtype=np.float64)
        out = []
        for i in range(len(self.cameras)):
            self._view(i)
            box = self._body_box(i, v)
            if box is None:
                out.append((None, None))
            else:
                self._draw(flags, box)
                out.append((box, self._read(box, colour=False)))
        return out

    def depths(self, vertices, faces) -> list[np.ndarray]:
        """Per-camera depth maps (float32 metres along the optical axis, 0 = background)."""
        self._set_body(vertices, faces, shaded=False)
        self._show(body=True, studio=False)
        if not self._boxed:
            flags = self._pr.RenderFlags.DEPTH_ONLY | self._pr.RenderFlags.SKIP_CULL_FACES
            out = []
            for i in range(len(self.cameras)):
                self._view(i)
                out.append(np.array(self._render(flags=flags), copy=True))
            return out
        out = []
        for i, (box, raw) in enumerate(self._raw_depths(vertices, faces)):
            cam = self.cameras[i]
            depth = np.zeros((int(cam.height), int(cam.width)), np.float32)
            if box is not None:
                r0, r1, c0, c1 = box
                depth[r0:r1, c0:c1] = _linear_depth(raw, ZNEAR_M, ZFAR_M)
            out.append(depth)
        return out

    def masks(self, vertices, faces) -> list[np.ndarray]:
        """Binary silhouettes, one ``bool (height, width)`` array per camera.

        Parameters
        ----------
        vertices : (n, 3) array_like
            World coordinates (metres).
        faces : (m, 3) array_like of int
            Triangles indexing ``vertices``.

        Returns
        -------
        list of (H, W) bool ndarray
            ``True`` where the body covers the pixel centre (depth > 0).
        """
        if not self._boxed:
            return [d > 0 for d in self.depths(vertices, faces)]
        self._set_body(vertices, faces, shaded=False)
        self._show(body=True, studio=False)
        out = []
        for i, (box, raw) in enumerate(self._raw_depths(vertices, faces)):
            cam = self.cameras[i]
            mask = np.zeros((int(cam.height), int(cam.width)), bool)
            if box is not None:
                r0, r1, c0, c1 = box
                # pyrender's linear depth is > 0 exactly where the window depth is < 1
                mask[r0:r1, c0:c1] = raw != 1.0
            out.append(mask)
        return out

    def images(self, vertices, faces, vertex_colors=None) -> list[np.ndarray]:
        """Colour views: the lit body in front of the blue floor and curtains.

        Parameters
        ----------
        vertices, faces : array_like
            As in :meth:`masks`.
        vertex_colors : (n, 3|4) array_like, optional
            Per-vertex colours (floats in 0..1 or 0..255); default :data:`SKIN_RGB`.

        Returns
        -------
        list of (H, W, 3) uint8 ndarray

        Notes
        -----
        Only the body's pixel box is rendered; the rest of the view is the background
        plate (no shadows or reflections: away from the body the two are the same
        pixels).
        """
        self._require_images()
        plates = self._background_plates() if self._boxed else None
        self._set_body(vertices, faces, vertex_colors, shaded=True)
        self._show(body=True, studio=True)
        if not self._boxed:
            return self._render_colour()
        v = np.asarray(vertices, dtype=np.float64)
        out = []
        for i in range(len(self.cameras)):
            self._view(i)
            box = self._body_box(i, v)
            image = plates[i].copy()
            if box is not None:
                self._draw(self._pr.RenderFlags.NONE, box)
                r0, r1, c0, c1 = box
                image[r0:r1, c0:c1] = self._read(box, colour=True)
            out.append(image)
        return out

    def backgrounds(self) -> list[np.ndarray]:
        """Background plates: the same studio and lighting without the person."""
        self._require_images()
        return [p.copy() for p in self._background_plates()]

    def _background_plates(self) -> list[np.ndarray]:
        """The plates, rendered once per renderer (the studio never changes)."""
        if self._plates is None:
            self._show(body=False, studio=True)
            try:
                self._plates = self._render_colour()
            finally:
                self._show(body=True, studio=True)
        return self._plates

    def _require_images(self) -> None:
        if not self.with_images:
            raise RuntimeError("colour rendering needs Renderer(rig, images=True)")

    def _render_colour(self) -> list[np.ndarray]:
        out = []
        for i in range(len(self.cameras)):
            self._view(i)
            color, _ = self._render()
            out.append(np.array(color[..., :3], dtype=np.uint8, copy=True))
        return out


def _linear_depth(window, z_near: float, z_far: float) -> np.ndarray:
    """Metric depth from window depth, pyrender's formula and float32 arithmetic (0 = none)."""
    depth = np.array(window, dtype=np.float32, copy=True)
    inf_inds = depth == 1.0
    depth = 2.0 * depth - 1.0
    noninf = np.logical_not(inf_inds)
    depth[noninf] = (2.0 * z_near * z_far) / (z_far + z_near - depth[noninf] * (z_far - z_near))
    depth[inf_inds] = 0.0
    return depth


class _ProgramCache:
    """pyrender's shader program cache, keyed by the shaders and defines only.

    pyrender keys its cache by ``OpenGL.contextdata.getContext()`` too, and under
    OSMesa that is a new ctypes object on every call, so the key never matched:
    every mesh of every view compiled (and kept) a new program, which llvmpipe then
    compiled to machine code again at the first draw. One cache belongs to one
    pyrender renderer, which lives in one context, so the context is not needed in
    the key. The programs are pyrender's own (same sources, same defines).
    """

    def __init__(self, pyrender):
        self._cache = pyrender.shader_program.ShaderProgramCache()
        self._programs = {}

    def get_program(self, vertex_shader, fragment_shader, geometry_shader=None, defines=None):
        key = (vertex_shader, fragment_shader, geometry_shader,
               tuple(sorted((defines or {}).items())))
        program = self._programs.get(key)
        if program is None:
            program = self._cache.get_program(vertex_shader, fragment_shader,
                                              geometry_shader=geometry_shader, defines=defines)
            self._programs[key] = program
        return program

    def clear(self):
        self._cache.clear()
        self._programs = {}

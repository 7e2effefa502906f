"""The studio around the synthetic person: floor, curtains, key lights, smooth normals.

The paper's studio (section 2.1, Fig. 1) is blue floor and blue curtains, so that
background subtraction on colour separates the person; :class:`synth.render.Renderer`
puts these meshes and lights in its scene for colour views and background plates.
"""

from __future__ import annotations

import numpy as np

__all__ = ["studio_meshes", "vertex_normals", "light_pose"]


def studio_meshes(pyrender, radius_m: float, height_m: float, segments: int = 24, *,
                  floor_rgb, curtain_rgb):
    """Floor disc and a ring of vertical curtains around the capture area.

    Parameters
    ----------
    pyrender : module
        The imported ``pyrender`` (imported by the renderer once the platform is set).
    radius_m, height_m : float
        Curtain ring radius and height (metres).
    segments : int
        Sides of the ring.
    floor_rgb, curtain_rgb : (3,) float
        Linear RGB colours.

    Returns
    -------
    list of pyrender.Mesh
        ``[floor, curtains]``, double-sided and rough.
    """
    ang = np.linspace(0.0, 2 * np.pi, segments, endpoint=False)
    ring = np.c_[radius_m * np.cos(ang), radius_m * np.sin(ang)]
    floor_v = np.vstack([[0.0, 0.0, 0.0], np.c_[ring, np.zeros(segments)]])
    idx = np.arange(segments)
    floor_f = np.c_[np.zeros(segments, int), 1 + idx, 1 + (idx + 1) % segments]
    curt_v = np.vstack([np.c_[ring, np.zeros(segments)], np.c_[ring, np.full(segments, height_m)]])
    a, b = idx, (idx + 1) % segments
    curt_f = np.vstack([np.c_[a, b, segments + b], np.c_[a, segments + b, segments + a]])

    def mesh(v, f, rgb, name):
        mat = pyrender.MetallicRoughnessMaterial(baseColorFactor=(*rgb, 1.0), metallicFactor=0.0,
                                                 roughnessFactor=1.0, doubleSided=True)
        prim = pyrender.Primitive(positions=v.astype(np.float32), indices=f.astype(np.uint32),
                                  normals=vertex_normals(v, f).astype(np.float32),
                                  material=mat, mode=4)
        return pyrender.Mesh([prim], name=name)

    return [mesh(floor_v, floor_f, floor_rgb, "floor"),
            mesh(curt_v, curt_f, curtain_rgb, "curtains")]


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted vertex normals (no trimesh processing, indices preserved).

    Parameters
    ----------
    vertices : (n, 3) array_like
    faces : (m, 3) array_like of int

    Returns
    -------
    (n, 3) float64 ndarray
        Unit normals (zero where no face has area).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    # the sums of np.add.at over the faces' first, second, then third corners, in that
    # order (bincount adds in input order: the same floats, a third of the time)
    corners = f.T.reshape(-1)
    n = np.stack([np.bincount(corners, weights=np.tile(fn[:, d], 3), minlength=len(v))
                  for d in range(3)], axis=1)
    norm = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(norm > 0, norm, 1.0)


def light_pose(direction) -> np.ndarray:
    """Pose whose -Z axis points along ``direction`` (pyrender lights shine down -Z)."""
    d = np.asarray(direction, dtype=np.float64)
    z = -d / np.linalg.norm(d)
    x = np.cross([0.0, 0.0, 1.0], z)
    if np.linalg.norm(x) < 1e-9:
        x = np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    pose = np.eye(4)
    pose[:3, :3] = np.c_[x, y, z]
    return pose

"""One transverse section of the hull (starboard half) and the polygon geometry behind it.

Axes are the body axes of DESIGN.md: y to starboard, z down, z = 0 the calm waterline.
A section is the starboard half-breadth curve y(z) from the keel (first point, largest z)
up to the deck (last point, smallest z); the full section is that curve and its mirror
image. All submerged properties refer to the waterline z = 0; `submerged(zw)` gives the
part below another waterline, re-referenced so that its own z = 0 is that waterline.

Areas and centroids are those of the polygon through the points (exact for the polyline),
so a section described by a sampled curve is integrated to the accuracy of its sampling.
"""

from __future__ import annotations

import numpy as np


def polygon_area_centroid(py: np.ndarray, pz: np.ndarray) -> tuple[float, float, float]:
    """Area (m^2, >= 0) and centroid (y, z) of a closed polygon given by its vertices.

    Any orientation; repeated and collinear vertices are harmless. Zero area gives a
    centroid at the mean of the vertices.
    """
    if py.size < 3:
        return 0.0, float(np.mean(py)) if py.size else 0.0, float(np.mean(pz)) if pz.size else 0.0
    y1, z1 = np.roll(py, -1), np.roll(pz, -1)
    cross = py * z1 - y1 * pz
    a2 = float(np.sum(cross))  # twice the signed area
    if abs(a2) < 1e-300:
        return 0.0, float(np.mean(py)), float(np.mean(pz))
    cy = float(np.sum((py + y1) * cross)) / (3.0 * a2)
    cz = float(np.sum((pz + z1) * cross)) / (3.0 * a2)
    return abs(a2) / 2.0, cy, cz


def clip_polygon(
    py: np.ndarray, pz: np.ndarray, ny: float, nz: float, c: float
) -> tuple[np.ndarray, np.ndarray]:
    """The part of a polygon where ny*y + nz*z >= c (one Sutherland-Hodgman pass, vectorised).

    For a non-convex polygon the result may contain zero-width slivers along the cut
    line; their area is zero, so areas and centroids of the result are exact.
    """
    d = ny * py + nz * pz - c
    d1 = np.roll(d, -1)
    y1, z1 = np.roll(py, -1), np.roll(pz, -1)
    inside = d >= 0.0
    crosses = (d >= 0.0) != (d1 >= 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(crosses, d / (d - d1), 0.0)
    iy = py + t * (y1 - py)
    iz = pz + t * (z1 - pz)
    # Per edge i: emit vertex i if inside, then the crossing point if the edge crosses.
    oy = np.stack([py, iy], axis=1).ravel()
    oz = np.stack([pz, iz], axis=1).ravel()
    keep = np.stack([inside, crosses], axis=1).ravel()
    return oy[keep], oz[keep]


class Section:
    """One transverse section, starboard half (see the module docstring for axes).

    Attributes:
        x: station, m (body axes, forward positive).
        y: half-breadths >= 0, m, keel first, deck last.
        z: z (down positive), m, strictly decreasing (keel first, deck last).
        beam: waterline beam 2*y(z=0), m (0 if the section does not cross z = 0).
        draft: keel depth below the waterline, m (0 for a dry section).
        area: submerged area (both sides), m^2.
        centroid_depth: depth of the centroid of the submerged area below z = 0, m.
    """

    __slots__ = ("x", "y", "z", "beam", "draft", "area", "centroid_depth")

    def __init__(self, x: float, y: np.ndarray, z: np.ndarray):
        y = np.asarray(y, dtype=float).copy()
        z = np.asarray(z, dtype=float).copy()
        if y.ndim != 1 or y.shape != z.shape or y.size < 1:
            raise ValueError("Section: y and z must be 1-D arrays of the same, nonzero length")
        if not (np.all(np.isfinite(y)) and np.all(np.isfinite(z))):
            raise ValueError("Section: y and z must be finite")
        if np.any(y < 0.0):
            raise ValueError("Section: half-breadths y must be >= 0")
        if np.any(np.diff(z) >= 0.0):
            raise ValueError("Section: z must be strictly decreasing (keel first, deck last)")
        y.setflags(write=False)
        z.setflags(write=False)
        self.x = float(x)
        self.y = y
        self.z = z
        self.beam = 2.0 * self.half_breadth(0.0)
        self.draft = max(float(z[0]), 0.0)
        area, _, cz = self._clipped(1.0, 0.0)
        self.area = area
        self.centroid_depth = cz if area > 0.0 else 0.0
        if area == 0.0:
            self.draft = 0.0

    # -- geometry -------------------------------------------------------------------------
    def half_breadth(self, z: float) -> float:
        """Half-breadth at depth z (linear between points), m; 0 outside keel..deck."""
        if z > self.z[0] or z < self.z[-1]:
            return 0.0
        return float(np.interp(-z, -self.z, self.y))

    def polygon(self) -> tuple[np.ndarray, np.ndarray]:
        """Vertices (y, z) of the closed full section: starboard keel->deck, port deck->keel."""
        return np.concatenate([self.y, -self.y[::-1]]), np.concatenate([self.z, self.z[::-1]])

    def _clipped(self, nz: float, c: float, ny: float = 0.0) -> tuple[float, float, float]:
        py, pz = self.polygon()
        qy, qz = clip_polygon(py, pz, ny, nz, c)
        return polygon_area_centroid(qy, qz)

    def immersed(self, heel: float, sinkage: float) -> tuple[float, float, float]:
        """Area (m^2) and centroid (y, z) of the part below a heeled, sunk waterline.

        With the ship heeled by `heel` (rad, starboard down) and its origin `sinkage` m below
        the calm surface, a body point is wet where y*sin(heel) + z*cos(heel) >= -sinkage.
        """
        return self._clipped(float(np.cos(heel)), -float(sinkage), ny=float(np.sin(heel)))

    def submerged(self, z_waterline: float = 0.0) -> Section:
        """The part below the waterline z = z_waterline, with z re-referenced to it.

        The result's z is measured from that waterline (z_new = z - z_waterline), so its
        beam, draft and area are those at that waterline. A dry result is a single point.
        """
        zw = float(z_waterline)
        below = self.z > zw
        if not np.any(below):
            return Section(self.x, np.zeros(1), np.zeros(1))
        y = list(self.y[below])
        z = list(self.z[below] - zw)
        if zw >= self.z[-1]:  # the waterline cuts the section: close it at the waterline
            y.append(self.half_breadth(zw))
            z.append(0.0)
        return Section(self.x, np.asarray(y), np.asarray(z))

    def __repr__(self) -> str:
        return (
            f"Section(x={self.x:.4g}, beam={self.beam:.4g}, draft={self.draft:.4g}, "
            f"area={self.area:.4g}, points={self.y.size})"
        )

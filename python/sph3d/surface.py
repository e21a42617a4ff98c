"""Closed triangulated surfaces for the scene builder (sph3d.scene): read from
STL with meshio, checked closed and free of self-intersections, and their
signed distance (negative inside) at any points."""

from pathlib import Path

import numpy as np


class SceneError(ValueError):
    """A scene that cannot be built (the message says what and where)."""


class Surface:
    """A closed, oriented triangle surface: signed distance (negative inside)."""

    def __init__(self, points, triangles, name="surface"):
        self.name = name
        p = np.asarray(points, float)
        t = np.asarray(triangles, np.int64)
        # merge coincident vertices (STL repeats them per triangle)
        scale = max(1e-300, float(np.abs(p).max()))
        key = np.round(p / scale * 1e9).astype(np.int64)
        _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
        self.points = p[first]
        self.tri = inv.reshape(-1)[t]
        self.tri = self.tri[(self.tri[:, 0] != self.tri[:, 1]) & (self.tri[:, 1] != self.tri[:, 2]) &
                            (self.tri[:, 0] != self.tri[:, 2])]
        if len(self.tri) < 4:
            raise SceneError("sph3d scene: %s has %d triangles: not a closed surface" % (name, len(self.tri)))
        self.check_closed()
        self.check_self_intersection()
        v = self.points[self.tri]
        self.v0, self.v1, self.v2 = v[:, 0], v[:, 1], v[:, 2]
        self.lo, self.hi = self.points.min(axis=0), self.points.max(axis=0)
        vol = np.einsum("ij,ij->i", self.v0, np.cross(self.v1, self.v2)).sum() / 6.0
        if abs(vol) <= 0:
            raise SceneError("sph3d scene: %s encloses no volume" % name)
        self.volume = abs(vol)

    @classmethod
    def read(cls, path, where="surface"):
        import meshio
        if not Path(path).is_file():
            raise SceneError("sph3d scene: %s: no STL file %s" % (where, path))
        try:
            m = meshio.read(path)
        except Exception as e:    # meshio raises several kinds on a bad file
            raise SceneError("sph3d scene: %s: cannot read %s as STL (%s)" % (where, path, e)) from None
        tri = [c.data for c in m.cells if c.type == "triangle"]
        if not tri:
            raise SceneError("sph3d scene: %s: %s holds no triangles" % (where, path))
        return cls(m.points, np.concatenate(tri), name="%s (%s)" % (where, Path(path).name))

    def check_closed(self):
        e = np.sort(np.concatenate([self.tri[:, [0, 1]], self.tri[:, [1, 2]], self.tri[:, [2, 0]]]), axis=1)
        _, cnt = np.unique(e, axis=0, return_counts=True)
        if np.any(cnt != 2):
            n1, nm = int((cnt == 1).sum()), int((cnt > 2).sum())
            raise SceneError("sph3d scene: %s is not a closed surface: %d edges belong to one triangle only "
                             "(holes), %d to more than two" % (self.name, n1, nm))

    def check_self_intersection(self):
        """Every triangle edge against every triangle it does not touch (Moller-Trumbore)."""
        v = self.points[self.tri]
        lo, hi = v.min(axis=1), v.max(axis=1)
        eps = 1e-9 * float(np.ptp(self.points, axis=0).max())
        for k in range(len(self.tri)):
            cand = np.nonzero(np.all(hi >= lo[k] - eps, axis=1) & np.all(lo <= hi[k] + eps, axis=1))[0]
            cand = cand[~np.isin(self.tri[cand], self.tri[k]).any(axis=1)]    # share no vertex
            if not len(cand):
                continue
            for a, b in ((0, 1), (1, 2), (2, 0)):
                p0, p1 = v[k, a], v[k, b]
                if _segment_hits(p0, p1, v[cand]).any():
                    raise SceneError("sph3d scene: %s intersects itself (triangle %d crosses another)" % (self.name, k + 1))

    def signed_distance(self, x, chunk=None):
        """Distance to the surface, negative inside (inside: winding number > 1/2)."""
        x = np.asarray(x, float)
        d = np.empty(len(x))
        chunk = chunk or max(16, int(2e5 // len(self.tri)))    # arrays of chunk x triangles x 3
        for s in range(0, len(x), chunk):
            p = x[s:s + chunk]
            dist = np.sqrt(_point_triangle_d2(p, self.v0, self.v1, self.v2).min(axis=1))
            w = _winding(p, self.v0, self.v1, self.v2)
            d[s:s + chunk] = np.where(np.abs(w) > 0.5, -dist, dist)
        return d


def _segment_hits(p0, p1, tris):
    d = p1 - p0
    e1, e2 = tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]
    h = np.cross(d, e2)
    a = np.einsum("ij,ij->i", e1, h)
    ok = np.abs(a) > 1e-14 * (np.linalg.norm(d) * np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1) + 1e-300)
    f = np.where(ok, 1.0 / np.where(ok, a, 1.0), 0.0)
    s = p0 - tris[:, 0]
    u = f * np.einsum("ij,ij->i", s, h)
    q = np.cross(s, e1)
    vv = f * (q @ d)
    t = f * np.einsum("ij,ij->i", e2, q)
    tol = 1e-9
    return ok & (u > tol) & (vv > tol) & (u + vv < 1 - tol) & (t > tol) & (t < 1 - tol)


def _point_triangle_d2(p, a, b, c):
    """Squared distances (npoints x ntriangles) from points to triangles (Ericson's regions)."""
    P = p[:, None, :]
    ab, ac = (b - a)[None], (c - a)[None]
    ap = P - a[None]
    d1, d2 = np.einsum("ijk,ijk->ij", np.broadcast_to(ab, ap.shape), ap), np.einsum("ijk,ijk->ij", np.broadcast_to(ac, ap.shape), ap)
    bp = P - b[None]
    d3, d4 = np.einsum("ijk,ijk->ij", np.broadcast_to(ab, bp.shape), bp), np.einsum("ijk,ijk->ij", np.broadcast_to(ac, bp.shape), bp)
    cp = P - c[None]
    d5, d6 = np.einsum("ijk,ijk->ij", np.broadcast_to(ab, cp.shape), cp), np.einsum("ijk,ijk->ij", np.broadcast_to(ac, cp.shape), cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
        # edge and vertex regions
        t_ab = np.clip(np.where(d1 - d3 != 0, d1 / (d1 - d3), 0.0), 0, 1)
        t_ac = np.clip(np.where(d2 - d6 != 0, d2 / (d2 - d6), 0.0), 0, 1)
        t_bc = np.clip(np.where((d4 - d3) + (d5 - d6) != 0, (d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0), 0, 1)
    A, AB, AC = a[None], ab, ac
    q_face = A + v[..., None] * AB + w[..., None] * AC
    q_ab = A + t_ab[..., None] * AB
    q_ac = A + t_ac[..., None] * AC
    q_bc = b[None] + t_bc[..., None] * (c - b)[None]
    q = q_face
    q = np.where(((vc <= 0) & (d1 >= 0) & (d3 <= 0))[..., None], q_ab, q)
    q = np.where(((vb <= 0) & (d2 >= 0) & (d6 <= 0))[..., None], q_ac, q)
    q = np.where(((va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0))[..., None], q_bc, q)
    q = np.where(((d1 <= 0) & (d2 <= 0))[..., None], np.broadcast_to(A, q.shape), q)
    q = np.where(((d3 >= 0) & (d4 <= d3))[..., None], np.broadcast_to(b[None], q.shape), q)
    q = np.where(((d6 >= 0) & (d5 <= d6))[..., None], np.broadcast_to(c[None], q.shape), q)
    return ((P - q) ** 2).sum(axis=-1)


def _winding(p, a, b, c):
    """The generalized winding number of each point (Van Oosterom-Strackee solid angles / 4 pi)."""
    A, B, C = a[None] - p[:, None], b[None] - p[:, None], c[None] - p[:, None]
    la, lb, lc = (np.linalg.norm(X, axis=-1) for X in (A, B, C))
    num = np.einsum("ijk,ijk->ij", A, np.cross(B, C))
    den = la * lb * lc + np.einsum("ijk,ijk->ij", A, B) * lc + np.einsum("ijk,ijk->ij", B, C) * la + \
        np.einsum("ijk,ijk->ij", C, A) * lb
    return (2.0 * np.arctan2(num, den)).sum(axis=1) / (4.0 * np.pi)

"""<drawextrude>: a polyline extruded along a vector, as GenCase draws it.

On the lattice the extrusion is the surface of its quads (two triangles each, the triangle
surface rule of ``gencase.shapes``), one surface per layer of ``<layers vdp>``; a layer is
the polyline offset in its plane by vdp*dp along the normals cross(edge, extrusion) with
mitred corners (conformance probe 21_extrude).

In free draw mode (``<setfrdrawmode auto="true">``) GenCase puts particles on each quad
off the lattice (probe 64_extrude_freedraw): a quad with sides a (the segment) and b (the
extrusion) gets the (na+1) x (nb+1) points p0 + i*a/na + j*b/nb with
na, nb = free_intervals(|a|), free_intervals(|b|); quads sharing an edge share its points
(drawn once).
The free particles take the place of the lattice nodes closer than 0.75 dp to them.
Each layer of ``<layers vdp>`` is the polyline offset as on the lattice, drawn the same
way; a quad whose points would be closer than 0.75 dp along a side stops GenCase
(``too_sharp``).  In a 2-D case the particles are those of the section of the quads by the
plane of the case (``free_points_2d``).
"""

from __future__ import annotations

import numpy as np

# free particles closer than this (in dp) to a later one are removed, and so are the
# lattice nodes that close to a free particle (64_extrude_freedraw: removed at 0.748 dp,
# kept at 0.755 and 0.792 dp)
FREE_MIN_DIST = 0.75


def offset_polyline(p, vn, dist, closed):
    """The polyline p (n,3) offset by dist (m) along its in-plane normals cross(edge, vn)
    (vn: unit extrusion direction), with mitred corners."""
    p = np.asarray(p, dtype=np.float64)
    if dist == 0:
        return p
    n = len(p)
    segs = [(i, (i + 1) % n) for i in range(n if closed else n - 1)]
    normals = []
    for i, j in segs:
        nr = np.cross(p[j] - p[i], vn)
        nn = np.linalg.norm(nr)
        normals.append(nr / nn if nn > 0 else np.zeros(3))
    out = []
    for k in range(n):
        ns = [normals[s] for s, (i, j) in enumerate(segs) if j == k] + \
             [normals[s] for s, (i, j) in enumerate(segs) if i == k]
        if len(ns) == 1:
            out.append(p[k] + dist * ns[0])
            continue
        m = ns[0] + ns[1]
        mm = np.linalg.norm(m)
        if mm < 1e-12:
            out.append(p[k] + dist * ns[0])
            continue
        m = m / mm
        out.append(p[k] + dist * m / max(float(m @ ns[0]), 1e-6))
    return np.array(out)


def segments(q, closed):
    """(start, end) pairs of the polyline q, closing it back to its first point if closed."""
    return list(zip(q[:-1], q[1:])) + ([(q[-1], q[0])] if closed else [])


def surface_triangles(q, v, closed):
    """Triangles (2 per segment) of the polyline q extruded by the vector v."""
    tris = []
    for a, b in segments(q, closed):
        tris += [np.array([a, b, b + v]), np.array([a, b + v, a + v])]
    return tris


def free_intervals(length, dp):
    """Intervals of at most dp GenCase cuts a free-drawn length (m) into: n = trunc(
    length/dp), one more where n dp fall short of the length, in double precision
    (4.43 dp gets 5; 0.07/0.01 = 7.000000000000001 gets 7, 0.20000000000000004/0.05 gets
    5; probes 80, 92 and 93)."""
    n = int(length / dp)
    return max(1, n + 1 if n * dp < length else n)


def quad_intervals(a, b, v, dp):
    """Intervals of a free-drawn quad (segment a-b extruded by v) along its two sides,
    free_intervals of the sides measured between its corners."""
    return (free_intervals(np.linalg.norm(b - a), dp),
            free_intervals(np.linalg.norm((a + v) - a), dp))


def too_sharp(polylines, v, closed, dp):
    """Whether a quad of the polylines extruded by v would space its points closer than
    FREE_MIN_DIST*dp along a side, where GenCase stops with "Quad is a rhomboid too sharp
    for FreeDrawMode" (81_extrude_freedraw_layers: a side of 1.45 dp in 2 intervals, or
    an offset layer shortened by an acute corner)."""
    for q in polylines:
        for a, b in segments(q, closed):
            na, nb = quad_intervals(a, b, v, dp)
            if min(np.linalg.norm(b - a) / na, np.linalg.norm(v) / nb) < FREE_MIN_DIST * dp:
                return True
    return False


def free_points(polylines, v, closed, dp):
    """Free draw mode particles of the polylines (one per layer, each (n,3)) extruded by v: on
    every quad a grid of free_intervals(side) intervals per side, the sides measured
    between the quad's corners (an extrusion of 0.2 from y = 0.1 with dp 0.05 gets 5,
    one of 0.07 with dp 0.01 gets 7), drawn quad after quad; a quad's points remove the
    points of the quads before it that lie closer than FREE_MIN_DIST*dp (at a corner of
    the polyline the later segment's points stay; on a shared edge its points are drawn
    once). Returns (kept (N,3), every point drawn (M,3)): the lattice nodes near any
    point drawn are erased."""
    pieces = []
    for q in polylines:
        for a, b in segments(q, closed):
            na, nb = quad_intervals(a, b, v, dp)
            i, j = np.meshgrid(np.arange(na + 1), np.arange(nb + 1), indexing="ij")
            pieces.append(a + (i.reshape(-1, 1) / na) * (b - a) + (j.reshape(-1, 1) / nb) * v)
    return drawn_in_order(pieces, dp)


def free_points_2d(q, v, closed, dp, y0):
    """Free draw mode particles of the polyline q extruded by v in a 2-D case (the plane
    y = y0; probes 79_extrude_freedraw_2d, 95_free_extrude_2d_rounding): the section of
    every quad by that plane, a segment of length L, gets rint(L/dp) equal intervals
    (rounded half to even: 4.5 dp gets 4); a section along z is drawn as its two halves,
    each of rint(half/dp) intervals (a section of 5 dp as 2.5000000000000004 and
    2.4999999999999996: 3 and 2), the second from its far end back to the middle (the
    drawing order shows in GenCase's idp order, gencase.free_order).  Points are drawn
    and removed as in free_points.  A polyline whose extrusion does not reach the plane
    gives no particle; None for an extrusion in the plane (GenCase stops: "Quad is a
    rhomboid too sharp")."""
    if v[1] == 0:
        return None
    t = (y0 - q[:, 1]) / v[1]
    if np.any(t < -1e-9) or np.any(t > 1 + 1e-9):
        return np.zeros((0, 3)), np.zeros((0, 3))
    sec = q + t[:, None] * v
    sec[:, 1] = y0
    pieces = []
    for a, b in segments(sec, closed):
        pieces += section_pieces(a, b, dp)
    return drawn_in_order(pieces, dp)


def section_pieces(a, b, dp):
    """The points GenCase draws on the segment a-b of a 2-D section, in drawing order:
    rint(L/dp) equal intervals, or for a segment along z its two halves, each of
    rint(half/dp) intervals, the second from b back to the middle (free_points_2d)."""
    pieces = []
    halves = [(a, (a + b) / 2), ((a + b) / 2, b)] if a[0] == b[0] else [(a, b)]
    for h, (c, d) in enumerate(halves):
        n = max(1, int(np.rint(np.linalg.norm(d - c) / dp)))
        points = c + (np.arange(n + 1)[:, None] / n) * (d - c)
        pieces.append(points[::-1] if h else points)
    return pieces


def drawn_in_order(pieces, dp):
    """Points of the pieces (each (k,3)) drawn one after another, each removing the points
    kept before it closer than FREE_MIN_DIST*dp: (kept (N,3), every point drawn (M,3))."""
    kept = np.zeros((0, 3))
    for Q in pieces:
        kept = np.vstack([kept[~near(kept, Q, FREE_MIN_DIST * dp)], Q])
    return kept, np.vstack(pieces) if pieces else kept


def near(A, B, r):
    """For each point of A (n,3): is a point of B (m,3) closer than r?"""
    out = np.zeros(len(A), dtype=bool)
    if len(A) == 0 or len(B) == 0:
        return out
    lo, hi = B.min(0) - r, B.max(0) + r
    cand = np.nonzero(np.all((A >= lo) & (A <= hi), axis=1))[0]
    for s in range(0, len(cand), 256):
        c = cand[s:s + 256]
        d2 = ((A[c, None, :] - B[None, :, :]) ** 2).sum(-1)
        out[c] = (d2 < r * r).any(1)
    return out

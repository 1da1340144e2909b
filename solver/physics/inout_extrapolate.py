"""Warp kernels of the inlet/outlet buffers (PHYSICS.md §8.3-8.6).

- :func:`assign_zones_kernel`: the zone of every buffer particle (type 4) from its position:
  the zone whose box limit is nearest (distance 0 inside the box), lowest index on ties.
  The zone is a function of the position only, so nothing per particle has to be stored in
  parts or permuted with the solver's sort, and a restart finds the same zones.
- :func:`buffer_analytic_kernel`: imposed velocity ``v(z,t) n`` (uniform / linear /
  parabolic, fixed or variable in time; 0 above zsurf with refilling 0) and density
  (rho0 or hydrostatic below zsurf).
- :func:`extrapolate_kernel`: ghost-node extrapolation of density and/or velocity
  (``InteractionInOutExtrap_Double``): sums over normal fluid particles (type 3) within 2h
  of the mirror image ``x_g = x_p + 2 d n`` (d from the zone's plane in float32, as
  DualSPHysics; neighbours closer than rr2 = 1e-18 m^2 left out) with the solver's kernels
  (:mod:`sphsolver.kernels`) and cell list (:mod:`sphsolver.neighbours`); first order when
  ``|det A| >= determlimit``, Shepard when ``A11 > 0``, unchanged otherwise.  Accumulated
  in float64 (DualSPHysics ``extrapolatemode`` 3; the velocity rows use the gradient of
  each component, where the DualSPHysics 3-D code reuses the x-gradient for v_y).
- :func:`gauge_kernel`: kernel-interpolated fill fraction ``sum (m_b / rho_b) W`` of all
  fluid (normal and buffer particles) on the points of a vertical gauge (calculated zsurf;
  DualSPHysics v5.4 ``JGaugeMesh::CalculeCpuT``, whose mass sum is this times m_f).
- :func:`constrain_motion_kernel`: keeps only the displacement along n for buffer particles
  of zones whose particles move along the normal only (interpolated velocity).
"""

from __future__ import annotations

from typing import Any

import warp as wp

from ..kernels import kernel_fac, kernel_w
from ..neighbours import CellGrid, cell_hi, cell_linear, cell_lo
from ..state import (FAIL_CAPACITY, I_FAIL, I_FAIL_IDP, I_FAIL_IDX, I_FAIL_WHAT, I_HALT,
                     I_NEXT_IDP, I_NP, T_FAIL_VAL)
from .inout_zsurf_line import ZsurfColumns, below_zsurf, column_level

TYPE_FLUID = 3
TYPE_BUFFER = 4


@wp.func
def box_outside_distance(p: wp.vec3d, lo: wp.vec3d, hi: wp.vec3d) -> wp.float64:
    """Euclidean distance of ``p`` to the box [lo, hi] (0 inside; infinite bounds allowed)."""
    s = wp.float64(0.0)
    for a in range(3):
        d = wp.float64(0.0)
        if p[a] < lo[a]:
            d = lo[a] - p[a]
        elif p[a] > hi[a]:
            d = p[a] - hi[a]
        s += d * d
    return wp.sqrt(s)


@wp.func
def halted_or_beyond(ictl: wp.array(dtype=wp.int32), i: int) -> bool:
    """Whether thread i has nothing to do: the step is halted (``ictl[I_HALT]``, set by the
    solver when a batch of steps ends early) or i is not below the count ``ictl[I_NP]``."""
    return ictl[I_HALT] != 0 or i >= ictl[I_NP]


@wp.func
def reserve_slots(ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64), k: int,
                  capacity: int) -> bool:
    """One thread: k new particles at [n, n + k) join the count and take the ids from
    ``ictl[I_NEXT_IDP]`` on; when n + k exceeds the capacity nothing changes and the step
    records the failure FAIL_CAPACITY (value n + k), which stops the run at the step's end.
    Returns whether the particles fit."""
    n = ictl[I_NP]
    if n + k > capacity:
        if wp.atomic_add(ictl, I_FAIL, 1) == 0:
            ictl[I_FAIL_WHAT] = FAIL_CAPACITY
            ictl[I_FAIL_IDX] = -1
            ictl[I_FAIL_IDP] = -1
            tctl[T_FAIL_VAL] = wp.float64(n + k)
        return False
    ictl[I_NP] = n + k
    ictl[I_NEXT_IDP] = ictl[I_NEXT_IDP] + k
    return True


@wp.kernel
def assign_zones_kernel(pos: wp.array(dtype=wp.vec3d), ptype: wp.array(dtype=Any),
                        ictl: wp.array(dtype=wp.int32), nzones: int,
                        box_lo: wp.array(dtype=wp.vec3d), box_hi: wp.array(dtype=wp.vec3d),
                        zone: wp.array(dtype=wp.int32)):
    """zone[i] for the particles i < n (launched over the capacity)."""
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    if int(ptype[i]) != TYPE_BUFFER:
        zone[i] = -1
        return
    best = int(0)
    bestd = wp.float64(1.0e300)
    for z in range(nzones):
        d = box_outside_distance(pos[i], box_lo[z], box_hi[z])
        if d < bestd:
            bestd = d
            best = z
    zone[i] = best


@wp.kernel
def buffer_analytic_kernel(pos: wp.array(dtype=wp.vec3d), zone: wp.array(dtype=wp.int32),
                           ictl: wp.array(dtype=wp.int32), direction: wp.array(dtype=wp.vec3d),
                           vel_on: wp.array(dtype=wp.int32), profile: wp.array(dtype=wp.int32),
                           c0: wp.array(dtype=wp.vec4), c1: wp.array(dtype=wp.vec4),
                           tfrac: wp.array(dtype=float), refilling: wp.array(dtype=wp.int32),
                           rho_mode: wp.array(dtype=wp.int32), zsurf: wp.array(dtype=float),
                           columns: ZsurfColumns, rho0: float, hydro_k: float,
                           inv_gamma: float, vel: wp.array(dtype=wp.vec3),
                           rho: wp.array(dtype=float)):
    """vel_on[z]: 1 when the zone's velocity is fixed/variable; tfrac[z] in [0,1] between
    the profiles c0 and c1; hydro_k = rho0 |g_z| / B; zsurf[z] the zone's level, or its
    column's level where the zone has gauge columns; particles i < n."""
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    z = zone[i]
    if z < 0:
        return
    pz = float(pos[i][2])
    zs64 = column_level(columns, z, pos[i], wp.float64(zsurf[z]))
    zs = float(zs64)
    if vel_on[z] == 1:
        a = c0[z]
        b = c1[z]
        v0 = float(0.0)
        v1 = float(0.0)
        if profile[z] == 0:
            v0 = a[0]
            v1 = b[0]
        elif profile[z] == 1:
            v0 = a[0] * pz + a[1]
            v1 = b[0] * pz + b[1]
        else:
            v0 = a[0] * pz * pz + a[1] * pz + a[2]
            v1 = b[0] * pz * pz + b[1] * pz + b[2]
        v = v0 + (v1 - v0) * tfrac[z]
        # the float32 level against the float64 height, as SetAnalyticalDataCpu
        if refilling[z] == 0 and pos[i][2] > zs64:
            v = 0.0
        d = wp.vec3(direction[z])
        vel[i] = wp.vec3(v * d[0], v * d[1], v * d[2])
    if rho_mode[z] == 0:
        rho[i] = rho0
    elif rho_mode[z] == 1:
        base = 1.0 + hydro_k * (zs - pz)
        r = rho0
        if base > 1.0:
            r = rho0 * wp.pow(base, inv_gamma)
        rho[i] = r


@wp.func
def store_extrapolated(i: int, dim: int, determ_limit: wp.float64, cr: int, cv: int,
                       A: wp.mat44d, srho: wp.float64, grho: wp.vec3d, sv: wp.vec3d,
                       gvx: wp.vec3d, gvy: wp.vec3d, gvz: wp.vec3d, dpos: wp.vec3d,
                       rho: wp.array(dtype=float), vel: wp.array(dtype=wp.vec3)):
    """Buffer particle i from the ghost-node sums: first order (the correction matrix A
    inverted, value and gradient at the ghost node carried to the particle, ``dpos`` =
    particle - ghost node) when |det A| >= determ_limit (3x3 of rows/columns 1, x, z in
    2-D), else Shepard (sum / A11) when A11 > 0, else unchanged."""
    zero = wp.float64(0.0)
    if dim == 2:
        A3 = wp.mat33d(A[0, 0], A[0, 1], A[0, 3], A[1, 0], A[1, 1], A[1, 3],
                       A[3, 0], A[3, 1], A[3, 3])
        det = wp.determinant(A3)
        if wp.abs(det) >= determ_limit:
            inv = wp.inverse(A3)
            if cr == 1:
                b = wp.vec3d(srho, grho[0], grho[2])
                s = inv * b
                rho[i] = float(s[0] - s[1] * dpos[0] - s[2] * dpos[2])
            if cv == 1:
                sx = inv * wp.vec3d(sv[0], gvx[0], gvx[2])
                sz = inv * wp.vec3d(sv[2], gvz[0], gvz[2])
                vel[i] = wp.vec3(float(sx[0] - sx[1] * dpos[0] - sx[2] * dpos[2]), 0.0,
                                 float(sz[0] - sz[1] * dpos[0] - sz[2] * dpos[2]))
        elif A[0, 0] > zero:
            if cr == 1:
                rho[i] = float(srho / A[0, 0])
            if cv == 1:
                vel[i] = wp.vec3(float(sv[0] / A[0, 0]), 0.0, float(sv[2] / A[0, 0]))
    else:
        det4 = wp.determinant(A)
        if wp.abs(det4) >= determ_limit:
            inv4 = wp.inverse(A)
            if cr == 1:
                s4 = inv4 * wp.vec4d(srho, grho[0], grho[1], grho[2])
                rho[i] = float(s4[0] - s4[1] * dpos[0] - s4[2] * dpos[1] - s4[3] * dpos[2])
            if cv == 1:
                sx4 = inv4 * wp.vec4d(sv[0], gvx[0], gvx[1], gvx[2])
                sy4 = inv4 * wp.vec4d(sv[1], gvy[0], gvy[1], gvy[2])
                sz4 = inv4 * wp.vec4d(sv[2], gvz[0], gvz[1], gvz[2])
                vel[i] = wp.vec3(
                    float(sx4[0] - sx4[1] * dpos[0] - sx4[2] * dpos[1] - sx4[3] * dpos[2]),
                    float(sy4[0] - sy4[1] * dpos[0] - sy4[2] * dpos[1] - sy4[3] * dpos[2]),
                    float(sz4[0] - sz4[1] * dpos[0] - sz4[2] * dpos[1] - sz4[3] * dpos[2]))
        elif A[0, 0] > zero:
            if cr == 1:
                rho[i] = float(srho / A[0, 0])
            if cv == 1:
                vel[i] = wp.vec3(float(sv[0] / A[0, 0]), float(sv[1] / A[0, 0]),
                                 float(sv[2] / A[0, 0]))


@wp.kernel
def extrapolate_kernel(grid: CellGrid, use_sorted_index: int, pos: wp.array(dtype=wp.vec3d),
                       ptype: wp.array(dtype=Any), zone: wp.array(dtype=wp.int32),
                       ictl: wp.array(dtype=wp.int32), plane: wp.array(dtype=wp.vec4d),
                       do_rho: wp.array(dtype=wp.int32), do_vel: wp.array(dtype=wp.int32),
                       determ_limit: wp.float64, h: float, kernel: int, dim: int,
                       mass: float, images: wp.array(dtype=wp.vec3d), nimg: int,
                       dom_lo: wp.vec3d, dom_hi: wp.vec3d,
                       vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float)):
    """Ghost-node extrapolation for buffer particles (zone >= 0); reads only normal fluid
    neighbours, so writing the buffer particles' own values in place is safe; particles
    i < n.  ``plane[z]``: (a, b, c, d) of the zone's plane in float32 values
    (:meth:`InOutZone.plane_f32`)."""
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    z = zone[i]
    if z < 0:
        return
    cr = do_rho[z]
    cv = do_vel[z]
    if cr == 0 and cv == 0:
        return
    xp = pos[i]
    # the ghost node from the float32 plane in float64 arithmetic, as DualSPHysics: for a
    # particle on the lattice it lands ~1e-8 m off the fluid particle mirrored there,
    # which then counts (the coincidence test is rr2 < 1e-18 m^2)
    pl = plane[z]
    nd = wp.vec3d(pl[0], pl[1], pl[2])
    dist = wp.abs(wp.dot(xp, nd) + pl[3]) / wp.length(nd)
    xg = xp + nd * (wp.float64(2.0) * dist)
    # float64 accumulators: rho sums, rho gradient, velocity sums and gradients, matrix A
    zero = wp.float64(0.0)
    srho = zero
    grho = wp.vec3d(zero, zero, zero)
    sv = wp.vec3d(zero, zero, zero)
    gvx = wp.vec3d(zero, zero, zero)   # grad of vx (d/dx, d/dy, d/dz)
    gvy = wp.vec3d(zero, zero, zero)
    gvz = wp.vec3d(zero, zero, zero)
    # matrix A accumulated as scalars (rows: W, dW/dx, dW/dy, dW/dz; columns 1, rx, ry, rz)
    a00 = zero
    a01 = zero
    a02 = zero
    a03 = zero
    a10 = zero
    a11 = zero
    a12 = zero
    a13 = zero
    a20 = zero
    a21 = zero
    a22 = zero
    a23 = zero
    a30 = zero
    a31 = zero
    a32 = zero
    a33 = zero
    kh2 = wp.float64(4.0) * wp.float64(h) * wp.float64(h)
    m = wp.float64(mass)
    for im in range(nimg):
        q = xg + images[im]
        if im > 0 and box_outside_distance(q, dom_lo, dom_hi) > wp.float64(2.0 * h):
            continue
        lo = cell_lo(grid, q)
        hi = cell_hi(grid, q)
        for ccz in range(lo[2], hi[2] + 1):
            for ccy in range(lo[1], hi[1] + 1):
                for ccx in range(lo[0], hi[0] + 1):
                    c = cell_linear(grid, ccx, ccy, ccz)
                    for k in range(grid.cell_start[c], grid.cell_end[c]):
                        j = k
                        if use_sorted_index == 1:
                            j = grid.sorted_index[k]
                        dr = q - pos[j]
                        rr2 = wp.dot(dr, dr)
                        if int(ptype[j]) == TYPE_FLUID and rr2 <= kh2 and rr2 >= wp.float64(1.0e-18):
                            r = float(wp.sqrt(rr2))
                            w = wp.float64(kernel_w(r, h, kernel, dim))
                            fac = wp.float64(kernel_fac(r, h, kernel, dim))
                            gw = dr * fac
                            vol = m / wp.float64(rho[j])
                            srho += m * w
                            grho += gw * m
                            vw = w * vol
                            vg = gw * vol
                            vj = wp.vec3d(vel[j])
                            sv += vj * vw
                            gvx += vg * vj[0]
                            gvy += vg * vj[1]
                            gvz += vg * vj[2]
                            a00 += vw
                            a01 += dr[0] * vw
                            a02 += dr[1] * vw
                            a03 += dr[2] * vw
                            a10 += vg[0]
                            a11 += dr[0] * vg[0]
                            a12 += dr[1] * vg[0]
                            a13 += dr[2] * vg[0]
                            a20 += vg[1]
                            a21 += dr[0] * vg[1]
                            a22 += dr[1] * vg[1]
                            a23 += dr[2] * vg[1]
                            a30 += vg[2]
                            a31 += dr[0] * vg[2]
                            a32 += dr[1] * vg[2]
                            a33 += dr[2] * vg[2]
    A = wp.mat44d(a00, a01, a02, a03, a10, a11, a12, a13, a20, a21, a22, a23,
                  a30, a31, a32, a33)
    store_extrapolated(i, dim, determ_limit, cr, cv, A, srho, grho, sv, gvx, gvy, gvz,
                       xp - xg, rho, vel)


@wp.kernel
def gauge_kernel(ictl: wp.array(dtype=wp.int32), grid: CellGrid, use_sorted_index: int,
                 pos: wp.array(dtype=wp.vec3d), ptype: wp.array(dtype=Any),
                 rho: wp.array(dtype=float),
                 points: wp.array(dtype=wp.vec3d), h: float, kernel: int, dim: int,
                 mass: float, images: wp.array(dtype=wp.vec3d), nimg: int, dom_lo: wp.vec3d,
                 dom_hi: wp.vec3d, out: wp.array(dtype=float)):
    """out[k] = sum over fluid and buffer particles of (m_f / rho_b) W(|x_k - x_b|)
    (dimensionless; periodic images of the point included)."""
    k = wp.tid()
    if ictl[I_HALT] != 0:
        return
    s = float(0.0)
    for im in range(nimg):
        p = points[k] + images[im]
        if im > 0 and box_outside_distance(p, dom_lo, dom_hi) > wp.float64(2.0 * h):
            continue
        lo = cell_lo(grid, p)
        hi = cell_hi(grid, p)
        for ccz in range(lo[2], hi[2] + 1):
            for ccy in range(lo[1], hi[1] + 1):
                for ccx in range(lo[0], hi[0] + 1):
                    c = cell_linear(grid, ccx, ccy, ccz)
                    for kk in range(grid.cell_start[c], grid.cell_end[c]):
                        j = kk
                        if use_sorted_index == 1:
                            j = grid.sorted_index[kk]
                        if int(ptype[j]) != TYPE_FLUID and int(ptype[j]) != TYPE_BUFFER:
                            continue
                        d = wp.vec3(p - pos[j])
                        s += mass / rho[j] * kernel_w(wp.length(d), h, kernel, dim)
    out[k] = s


@wp.kernel
def constrain_motion_kernel(pos_before: wp.array(dtype=wp.vec3d),
                            pos_after: wp.array(dtype=wp.vec3d), zone: wp.array(dtype=wp.int32),
                            ictl: wp.array(dtype=wp.int32),
                            normal_only: wp.array(dtype=wp.int32),
                            direction: wp.array(dtype=wp.vec3d)):
    """pos_after = pos_before + n (n . (pos_after - pos_before)) for the particles i < n of
    the zones ``normal_only`` (zone: each particle's zone at pos_before, -1 for none)."""
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    z = zone[i]
    if z < 0:
        return
    if normal_only[z] == 0:
        return
    d = pos_after[i] - pos_before[i]
    nd = direction[z]
    pos_after[i] = pos_before[i] + nd * wp.dot(d, nd)


# ----------------------------------------------------------------------------------------
# Per-step create / remove / convert on the device (§8.4 steps 2-4, simple refilling)
# ----------------------------------------------------------------------------------------
# counter columns of step_counts (nzones x 6): to_buffer, removed_input, removed_zsurf,
# removed_outflow, to_fluid, created
C_TO_BUFFER, C_REM_INPUT, C_REM_ZSURF, C_REM_OUT, C_TO_FLUID, C_CREATED = 0, 1, 2, 3, 4, 5
NCOUNT = 6


@wp.kernel
def classify_kernel(pos: wp.array(dtype=wp.vec3d), ptype: wp.array(dtype=wp.uint8),
                    excl: wp.array(dtype=wp.uint8), ictl: wp.array(dtype=wp.int32), nzones: int,
                    box_lo: wp.array(dtype=wp.vec3d), box_hi: wp.array(dtype=wp.vec3d),
                    plane_point: wp.array(dtype=wp.vec3d), direction: wp.array(dtype=wp.vec3d),
                    width: wp.array(dtype=wp.float64), treatment: wp.array(dtype=wp.int32),
                    refilling: wp.array(dtype=wp.int32), remove_above: wp.array(dtype=wp.int32),
                    zsurf: wp.array(dtype=wp.float64), columns: ZsurfColumns,
                    use_box_limit: int, zone: wp.array(dtype=wp.int32),
                    create: wp.array(dtype=wp.int32), counts: wp.array2d(dtype=wp.int32)):
    """Decides for each particle of [0, n): fluid in a zone with input treatment is removed
    (excl = 4) or converted (type 4); a buffer particle beyond the zone width (or above
    zsurf with remove) is removed, one that crossed the plane becomes fluid and, with
    simple refilling, asks for a new buffer particle (create = 1).  zone: the buffer zone
    after the step (-1 for others).  n is the solver's count ``ictl[I_NP]`` (device).
    zsurf[z]: the zone's level, or the level of the particle's column (``columns``)."""
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    create[i] = 0
    t = int(ptype[i])
    if int(excl[i]) != 0:
        zone[i] = -1
        return
    p = pos[i]
    if t == TYPE_FLUID:
        zone[i] = -1
        done = int(0)
        for z in range(nzones):
            if done == 0 and (treatment[z] != 0 or remove_above[z] != 0):
                inside = wp.dot(p - plane_point[z], direction[z]) < wp.float64(0.0)
                if use_box_limit == 1 and box_outside_distance(p, box_lo[z], box_hi[z]) > wp.float64(0.0):
                    inside = False
                if inside:
                    above = remove_above[z] != 0 and not below_zsurf(columns, z, p,
                                                                     zsurf[z])
                    if above:
                        excl[i] = wp.uint8(4)
                        wp.atomic_add(counts, z, C_REM_ZSURF, 1)
                        done = 1
                    elif treatment[z] == 2:
                        excl[i] = wp.uint8(4)
                        wp.atomic_add(counts, z, C_REM_INPUT, 1)
                        done = 1
                    elif treatment[z] == 1:
                        ptype[i] = wp.uint8(TYPE_BUFFER)
                        zone[i] = z
                        wp.atomic_add(counts, z, C_TO_BUFFER, 1)
                        done = 1
        return
    if t != TYPE_BUFFER:
        zone[i] = -1
        return
    best = int(0)
    bestd = wp.float64(1.0e300)
    for z in range(nzones):
        dd = box_outside_distance(p, box_lo[z], box_hi[z])
        if dd < bestd:
            bestd = dd
            best = z
    z = best
    d = -wp.dot(p - plane_point[z], direction[z])
    below = below_zsurf(columns, z, p, zsurf[z])
    above = remove_above[z] != 0 and not below
    if d > width[z]:
        excl[i] = wp.uint8(4)
        zone[i] = -1
        wp.atomic_add(counts, z, C_REM_OUT, 1)
    elif above:
        excl[i] = wp.uint8(4)
        zone[i] = -1
        wp.atomic_add(counts, z, C_REM_ZSURF, 1)
    elif d < wp.float64(0.0):
        ptype[i] = wp.uint8(TYPE_FLUID)
        zone[i] = -1
        wp.atomic_add(counts, z, C_TO_FLUID, 1)
        if refilling[z] != 2 and (refilling[z] == 0 or below):
            create[i] = z + 1
    else:
        zone[i] = z


@wp.kernel
def creation_flags_kernel(create: wp.array(dtype=wp.int32), ictl: wp.array(dtype=wp.int32),
                          flag: wp.array(dtype=wp.int32)):
    """1 where a particle of [0, n) asks for a new buffer particle, 0 elsewhere up to the
    launch dimension (the capacity), so a scan over the capacity gives the slots."""
    i = wp.tid()
    if ictl[I_HALT] != 0:
        return
    if i >= ictl[I_NP]:
        flag[i] = 0
        return
    if create[i] > 0:
        flag[i] = 1
    else:
        flag[i] = 0


@wp.kernel
def create_kernel(create: wp.array(dtype=wp.int32), flag: wp.array(dtype=wp.int32),
                  offset: wp.array(dtype=wp.int32), ictl: wp.array(dtype=wp.int32),
                  direction: wp.array(dtype=wp.vec3d), width: wp.array(dtype=wp.float64),
                  zone_mk: wp.array(dtype=wp.int32), rho0: float,
                  pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                  rho: wp.array(dtype=float), idp: wp.array(dtype=wp.uint32),
                  mk: wp.array(dtype=wp.uint16), ptype: wp.array(dtype=wp.uint8),
                  excl: wp.array(dtype=wp.uint8), zone: wp.array(dtype=wp.int32),
                  counts: wp.array2d(dtype=wp.int32)):
    """A new buffer particle at x - w n for every particle with create > 0, written at
    n + (exclusive prefix sum of the flags): ids next_idp + that offset, in index order
    (n = ``ictl[I_NP]``, next_idp = ``ictl[I_NEXT_IDP]``, both still those before the step:
    :func:`commit_created_kernel` advances them after this kernel).  Nothing is written
    when they do not all fit in the capacity (the commit records the failure); ``flag``
    and ``offset``: the creation flags over the capacity and their exclusive prefix sum."""
    n = ictl[I_NP]
    next_idp = ictl[I_NEXT_IDP]
    i = wp.tid()
    if halted_or_beyond(ictl, i):
        return
    c = create[i]
    if c <= 0:
        return
    z = c - 1
    wp.atomic_add(counts, z, C_CREATED, 1)
    last = flag.shape[0] - 1
    if n + offset[last] + flag[last] > pos.shape[0]:
        return
    k = offset[i]
    j = n + k
    pos[j] = pos[i] - direction[z] * width[z]
    vel[j] = wp.vec3(0.0, 0.0, 0.0)
    rho[j] = rho0
    idp[j] = wp.uint32(next_idp + k)
    mk[j] = wp.uint16(zone_mk[z])
    ptype[j] = wp.uint8(TYPE_BUFFER)
    excl[j] = wp.uint8(0)
    zone[j] = z


@wp.kernel
def commit_created_kernel(counts: wp.array2d(dtype=wp.int32), nzones: int,
                          ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                          capacity: int, new_range: wp.array(dtype=wp.int32),
                          total: wp.array2d(dtype=wp.int64)):
    """One thread: the k particles created this step join the count (ictl[I_NP] += k) and
    take their ids (ictl[I_NEXT_IDP] += k); ``new_range`` = (first new index, k) for
    :func:`fill_new_kernel`; the step's counts are added to ``total`` (read by the host
    only at output times).  n + k beyond the capacity is the failure "particle capacity
    exceeded" (value n + k): nothing is created and the run stops at the end of the step."""
    if ictl[I_HALT] != 0:
        return
    k = int(0)
    for z in range(nzones):
        k += counts[z, C_CREATED]
    new_range[0] = ictl[I_NP]
    new_range[1] = 0
    if not reserve_slots(ictl, tctl, k, capacity):
        return
    for z in range(nzones):
        for c in range(NCOUNT):
            total[z, c] = total[z, c] + wp.int64(counts[z, c])
    new_range[1] = k


@wp.kernel
def fill_new_kernel(ictl: wp.array(dtype=wp.int32), new_range: wp.array(dtype=wp.int32),
                    vel_m1: wp.array(dtype=wp.vec3),
                    rho_m1: wp.array(dtype=float), rho0: float):
    """Verlet n-1 state of the new particles [start, start + k) of ``new_range``: velocity
    0, density rho0 (launched over the capacity)."""
    i = wp.tid()
    if ictl[I_HALT] != 0:
        return
    if i < new_range[0] or i >= new_range[0] + new_range[1]:
        return
    vel_m1[i] = wp.vec3(0.0, 0.0, 0.0)
    rho_m1[i] = rho0


@wp.kernel
def zero_new_tau_kernel(ictl: wp.array(dtype=wp.int32), new_range: wp.array(dtype=wp.int32),
                        tau: wp.array(dtype=wp.spatial_vector)):
    """SPS stress of the new particles [start, start + k) of ``new_range``: 0."""
    i = wp.tid()
    if ictl[I_HALT] != 0:
        return
    if i < new_range[0] or i >= new_range[0] + new_range[1]:
        return
    tau[i] = wp.spatial_vector()


__all__ = ["classify_kernel", "creation_flags_kernel", "create_kernel", "commit_created_kernel",
           "fill_new_kernel", "zero_new_tau_kernel",
           "NCOUNT", "assign_zones_kernel", "buffer_analytic_kernel", "extrapolate_kernel",
           "gauge_kernel", "constrain_motion_kernel", "box_outside_distance"]

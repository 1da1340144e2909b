"""The fused interaction kernel: one pass over each particle's neighbours computes the
acceleration, the density rate, the viscous dt term, the SPS velocity gradient and the
shifting gradient (PHYSICS.md sections 3, 4, 5, 7; DualSPHysics ``InteractionForcesFluid``,
``InteractionForcesBound``).

Gather form (no atomics except the exact max reductions for dt): particle a (sorted index i)
loops over the particles b of the cells within ``grid.reach`` cells (half cells of side h,
+-2, by default; DualSPHysics ``-cellmode:h``) of every periodic image of its position (one
image, no loop, when no axis is periodic: compile-time switch); a pair interacts iff
1e-18 <= r^2 <= (2h)^2.  The arrays are in cell order with x fastest, so the cells of one
x-row are contiguous: for a fluid a the loop runs over (2 reach + 1)^2 row ranges (9 or 25 in
3D), not over cells; a boundary a, which interacts with fluid neighbours only, runs over the
fluid part [bound_end, cell_end) of each cell (division.py keeps a cell's boundary particles
first), so it reads no boundary neighbour.  Neighbour data read for every candidate: one packed float4 ``posc`` = (position
relative to its cell corner, float32; +-(cell x + 1), + for fluid types) written by
``pack_kernel`` after the division; r_ab = (local_a - local_b) + cell_size (cell_a - cell_b)
per axis in float32 (as DualSPHysics's PosCell; the local positions are float64 differences
rounded to float32, so r_ab is exact to float32 round-off of a few cell sizes).  The float4
``velrho`` (velocity, density) and press of b are read only for pairs within 2h.  All other arithmetic is float32, as in
DualSPHysics.

Fluid a (type 3), over fluid (types 2, 3, 4) and bound (0, 1) neighbours b:
    ace_a  = -sum m_b ((p_a+p_b)/(rho_a rho_b) + R_ab + Pi_ab) grad W + a_lam + a_SPS
    arho_a = rho_a sum (m_b/rho_b) v_ab . grad W + D_a
Bound a (DBC): arho_a = rho_a sum over fluid b of (m_b/rho_b) v_ab . grad W, ace = 0.
mDBC (``Config.mdbc``, compiled in only for Boundary=2): the same, except that DDT 1 keeps the
boundary pairs (physics/boundary_mdbc.py; the boundary densities come from its correction).
Buffer a (type 4): nothing (its own derivatives are ignored, PHYSICS.md 8.5).
Floating a (type 2; compiled in only for cases with floating bodies, ``Config.floating``):
as fluid, without DDT, shifting or SPS tensor; a floating neighbour b has the body's particle
mass (``ft_mass[mk_b]``), turns DDT 1 off for a when m_b <= 1.2 m_f (else its pair counts),
is skipped by DDT 2/3 and stops shifting mode 1 (PHYSICS.md 3, 7; physics/floating.py).
Without floating bodies a type 2 particle gets nothing (it cannot occur).
Also: fmax[F_VISC] = max over pairs of max(0, v_ab.r_ab/(r^2+eta^2)), fmax[F_ACE] = max |ace|
over fluid (and floating), fmax[F_VEL] = max |v| over fluid, floating and buffer (or all
with DtAllParticles).
Pressure p = B((rho/rho0)^gamma - 1) comes from ``pack_kernel`` run just before.
"""

from __future__ import annotations

import warp as wp

from .kernels import kernel_fac, kernel_w
from .neighbours import CellGrid, cell_coord, cell_hi, cell_linear, cell_lo, cell_ref
from .physics.density_diffusion import ddt_pair
from .physics.periodic import image_beyond_reach
from .physics.shifting import shift_phi
from .physics.viscosity_artificial import pi_ab
from .physics.viscosity_laminar_sps import laminar_pair, sps_tau, tau_dot
from .integrators import float_bits
from .state import FMAX_SLOTS, Config, Consts

_CACHE = {}


@wp.kernel
def compute_press(c: Consts, ictl: wp.array(dtype=wp.int32), rho: wp.array(dtype=float),
                  press: wp.array(dtype=float)):
    """Tait equation of state p = B[(rho/rho0)^gamma - 1] [Pa] for every active particle."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    press[i] = c.B * (wp.pow(rho[i] / c.rho0, c.gamma) - 1.0)


_LOAD4 = """
#if defined(__CUDA_ARCH__)
    const float4 v = __ldg(reinterpret_cast<const float4*>(a.data) + i);
    return wp::vec4(v.x, v.y, v.z, v.w);
#else
    return a.data[i];
#endif
"""


@wp.func_native(_LOAD4)
def load4(a: wp.array(dtype=wp.vec4), i: int) -> wp.vec4:
    """a[i] of a contiguous vec4 array read-only during the kernel, as one 128-bit load
    through the read-only cache on CUDA (Warp's vec4 has 4-byte alignment, so a plain
    a[i] compiles to four 32-bit loads)."""
    ...


@wp.func
def local_position(grid: CellGrid, p: wp.vec3d, cell: wp.vec3i) -> wp.vec3:
    """Position of ``p`` relative to the corner of cell ``cell`` (float64 difference, then
    float32) [m]; r_ab = (local_a - local_b) + cell_size (cell_a - cell_b) per axis."""
    cs = wp.float64(grid.cell_size)
    return wp.vec3(float(p[0] - (grid.origin[0] + cs * wp.float64(cell[0]))),
                   float(p[1] - (grid.origin[1] + cs * wp.float64(cell[1]))),
                   float(p[2] - (grid.origin[2] + cs * wp.float64(cell[2]))))


@wp.kernel
def pack_kernel(c: Consts, grid: CellGrid, ictl: wp.array(dtype=wp.int32),
                pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                rho: wp.array(dtype=float), ptype: wp.array(dtype=wp.uint8),
                posc: wp.array(dtype=wp.vec4), velrho: wp.array(dtype=wp.vec4),
                press: wp.array(dtype=float)):
    """Before each interaction (arrays in cell order, just after a division): the packed
    neighbour record posc = (position relative to its cell (float32, m), +-(cell x + 1):
    + for fluid types 2, 3, 4, - for bound types 0, 1), velrho = (velocity, density) and the
    Tait pressure
    p = B[(rho/rho0)^gamma - 1] [Pa]."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    p = pos[i]
    cc = cell_coord(grid, p)
    lp = local_position(grid, p, cc)
    w = float(cc[0] + 1)
    if int(ptype[i]) < 2:
        w = -w
    posc[i] = wp.vec4(lp[0], lp[1], lp[2], w)
    v = vel[i]
    r = rho[i]
    velrho[i] = wp.vec4(v[0], v[1], v[2], r)
    press[i] = c.B * (wp.pow(r / c.rho0, c.gamma) - 1.0)


@wp.func
def reduce_max(fmax: wp.array(dtype=wp.int32), k: int, i: int, v: float):
    """Maximum k of the non-negative v (see state.FMAX_SLOTS): the float32 bits of v, integer
    atomic max on slot i % FMAX_SLOTS; the plain read first keeps most threads from issuing
    an atomic (the maximum is exact whatever the order; NaN is never recorded)."""
    if v > 0.0:
        u = float_bits(v)
        idx = (i % FMAX_SLOTS) * 4 + k
        if u > fmax[idx]:
            wp.atomic_max(fmax, idx, u)


@wp.kernel
def fold_fmax(ictl: wp.array(dtype=wp.int32), fmax: wp.array(dtype=wp.int32)):
    """After an interaction, dim FMAX_SLOTS: entry k (slot 0) = the maximum over the slots of
    quantity k (exact; 4 (FMAX_SLOTS - 1) integer atomics)."""
    s = wp.tid()
    if ictl[1] != 0 or s == 0:
        return
    for k in range(4):
        v = fmax[s * 4 + k]
        if v > fmax[k]:
            wp.atomic_max(fmax, k, v)


@wp.kernel
def copy_tau(ictl: wp.array(dtype=wp.int32), src: wp.array(dtype=wp.spatial_vector),
             dst: wp.array(dtype=wp.spatial_vector)):
    """SPS: the tensor of this evaluation becomes the one the next evaluation uses."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    dst[i] = src[i]


@wp.func
def tensile_share(p: float, rho: float) -> float:
    """One particle's part of the cubic kernel's tensile correction R_ab = f^4 (R_a + R_b)
    (Monaghan 2000): R = 0.01 p / rho^2 for p > 0, else -0.2 p / rho^2 [m^5 kg^-1 s^-2]."""
    r = p / (rho * rho)
    if p > 0.0:
        return r * 0.01
    return r * (-0.2)


@wp.func
def no_penetration_pair(dp: float, r: float, dr: wp.vec3, gvec: wp.vec3,
                        dvm: wp.vec3) -> wp.spatial_vector:
    """mDBC2 NoPenetration (DualSPHysics v5.4 ``InteractionForcesFluid``/``ComputeNoPenVel``):
    the terms of the pair of fluid particle a and wall particle b to the per-axis correction
    (first 3: sum, last 3: count).  ``gvec`` = 2 n_b, ``u`` = gvec/|gvec|, ``dvm`` =
    v_a - v_motion,b, ``dr`` = r_a - r_b.  Pairs closer than 1.25 dp with u . dr < 0.75 |gvec|
    and |gvec| < 1.75 dp (the first wall layer); per axis k with dr_k u_k < 0.75 and
    |u_k| > 0.001 dp and a particle moving into the wall (dvm_k u_k < 0): count 1 and
    -(3 - 4 max(|dr_k/u_k|, 0.25)) dvm_k u_k^2."""
    out = wp.spatial_vector()
    if float(r) < 1.25 * dp:
        nl = wp.sqrt(wp.dot(gvec, gvec))
        u = gvec / nl
        if wp.dot(u, dr) < 0.75 * nl and nl < 1.75 * dp:
            for k in range(3):
                if dr[k] * u[k] < 0.75 and wp.abs(u[k]) > 0.001 * dp:
                    if dvm[k] * u[k] < 0.0:
                        ratio = wp.max(wp.abs(dr[k] / u[k]), 0.25)
                        out[k] = -(-4.0 * ratio + 3.0) * dvm[k] * u[k] * u[k]
                        out[k + 3] = 1.0
    return out


@wp.func
def no_penetration_velocity(npsum: wp.vec3, npcount: wp.vec3) -> wp.vec4:
    """(mean correction per axis with pairs, flag 10 when any axis has one, else 0)."""
    out = wp.vec4(0.0, 0.0, 0.0, 0.0)
    for k in range(3):
        if npcount[k] > 0.0:
            out[k] = npsum[k] / npcount[k]
            out[3] = 10.0
    return out


def make_interaction(cfg: Config, fast_math: bool = False):
    """The interaction kernel specialised for ``cfg`` (cached).  ``fast_math``: compiled with
    fast math (CUDA ``--use_fast_math``: approximate division, sqrt and pow to a few ulp,
    denormals flushed), as DualSPHysics is built (``USE_FAST_MATH=YES``); the solver uses it
    on CUDA only (``FLUMESPH_FAST_MATH``), so CPU results are unchanged."""
    key = cfg.key() + (bool(fast_math),)
    if key in _CACHE:
        return _CACHE[key]
    KER = cfg.kernel
    DIM = cfg.dim
    VISCO = cfg.visco
    DDT = cfg.ddt
    SHIFT = cfg.shift
    TENSILE = cfg.kernel == 1
    SPS = cfg.visco == 2
    PERIODIC = bool(cfg.periodic)
    FLOAT = bool(cfg.floating)
    MDBC = bool(cfg.mdbc)
    MDBC2 = bool(cfg.mdbc) and cfg.mdbc_slip >= 2
    NOPEN = MDBC2 and bool(cfg.mdbc_nopen)

    @wp.kernel(enable_backward=False, module="unique",
               module_options={"fast_math": bool(fast_math)})
    def interact(c: Consts, grid: CellGrid, images: wp.array(dtype=wp.vec3d), nimg: int,
                 ictl: wp.array(dtype=wp.int32), pos: wp.array(dtype=wp.vec3d),
                 posc: wp.array(dtype=wp.vec4), velrho: wp.array(dtype=wp.vec4),
                 vel: wp.array(dtype=wp.vec3), rho: wp.array(dtype=float),
                 press: wp.array(dtype=float), ptype: wp.array(dtype=wp.uint8),
                 tau: wp.array(dtype=wp.spatial_vector),
                 ace: wp.array(dtype=wp.vec3), arho: wp.array(dtype=float),
                 shift: wp.array(dtype=wp.vec3), tau_new: wp.array(dtype=wp.spatial_vector),
                 fmax: wp.array(dtype=wp.int32), mk: wp.array(dtype=wp.uint16),
                 ft_mass: wp.array(dtype=float), bmode: wp.array(dtype=wp.uint8),
                 tangvel: wp.array(dtype=wp.vec3), normal: wp.array(dtype=wp.vec3),
                 motvel: wp.array(dtype=wp.vec3), nopen: wp.array(dtype=wp.vec4),
                 bound_end: wp.array(dtype=wp.int32)):
        i = wp.tid()
        if ictl[1] != 0 or i >= ictl[0]:
            return
        ta = int(ptype[i])
        va = vel[i]
        if ta >= 2 or c.dt_all != 0:
            reduce_max(fmax, 1, i, wp.length(va))
        skip = ta == 4 or ta == 2
        if wp.static(FLOAT):
            skip = ta == 4
        if skip:
            ace[i] = wp.vec3(0.0, 0.0, 0.0)
            arho[i] = 0.0
            if wp.static(SHIFT > 0):
                shift[i] = wp.vec3(0.0, 0.0, 0.0)
            if wp.static(SPS):
                tau_new[i] = wp.spatial_vector()
            return
        a_fluid = ta == 3
        a_float = False
        noddt = int(0)
        if wp.static(FLOAT):
            # a floating particle interacts as a fluid one (no DDT, no shifting, no SPS tau)
            a_float = ta == 2
            a_fluid = ta == 3 or a_float
        pa = pos[i]
        rhoa = rho[i]
        pra = press[i]
        h = c.h
        acc = wp.vec3(0.0, 0.0, 0.0)
        csum = float(0.0)
        ddts = float(0.0)
        has_bound = int(0)
        viscdt = float(0.0)
        gradc = wp.vec3(0.0, 0.0, 0.0)
        divr = float(0.0)
        noshift = int(0)
        gvel = wp.mat33(0.0)
        taua = wp.spatial_vector()
        if wp.static(SPS):
            taua = tau[i]
        npsum = wp.vec3(0.0, 0.0, 0.0)
        npcount = wp.vec3(0.0, 0.0, 0.0)
        tensa = float(0.0)
        if wp.static(TENSILE):
            tensa = tensile_share(pra, rhoa)
        cs = grid.cell_size
        nim = int(1)
        if wp.static(PERIODIC):
            nim = nimg
        for im in range(nim):
            q = pa
            if wp.static(PERIODIC):
                q = pa + images[im]
                if im > 0:
                    if image_beyond_reach(q, c.dom_lo, c.dom_hi, wp.float64(2.0 * h)):
                        continue
            lo = cell_lo(grid, q)
            hi = cell_hi(grid, q)
            cq = cell_ref(grid, q)
            la = local_position(grid, q, cq)
            # posc[j][3] = +-(cell x + 1): r_ab,x = la_x - lb_x + cs (cq_x + 1 - |w_b|)
            cqx1 = float(cq[0] + 1)
            nrow = hi[0] - lo[0] + 1
            for cz in range(lo[2], hi[2] + 1):
                oz = la[2] + cs * float(cq[2] - cz)
                for cy in range(lo[1], hi[1] + 1):
                    oy = la[1] + cs * float(cq[1] - cy)
                    # the cells lo[0]..hi[0] of this row are contiguous in the sorted arrays:
                    # for a fluid particle one range [start of the first non-empty cell, end
                    # of the last one); a boundary particle reads the fluid part of each cell,
                    # [bound_end, cell_end) (division.py)
                    c0 = cell_linear(grid, lo[0], cy, cz)
                    js = int(0)
                    je = int(0)
                    nseg = nrow
                    if a_fluid:
                        nseg = 1
                        found = int(0)
                        for cc in range(c0, c0 + nrow):
                            ce = grid.cell_end[cc]
                            if ce > 0:
                                if found == 0:
                                    js = grid.cell_start[cc]
                                    found = 1
                                je = ce
                    for seg in range(nseg):
                        if not a_fluid:
                            js = bound_end[c0 + seg]
                            je = grid.cell_end[c0 + seg]
                        for j in range(js, je):
                            pcb = load4(posc, j)
                            wb = pcb[3]
                            b_fluid = wb > 0.0
                            dr = wp.vec3(la[0] - pcb[0] + cs * (cqx1 - wp.abs(wb)), oy - pcb[1],
                                         oz - pcb[2])
                            rr2 = wp.dot(dr, dr)
                            if rr2 > c.h4sq or rr2 < 1e-18:
                                continue
                            r = wp.sqrt(rr2)
                            fac = kernel_fac(r, h, KER, DIM)
                            grad = fac * dr
                            vrb = load4(velrho, j)
                            dv = wp.vec3(va[0] - vrb[0], va[1] - vrb[1], va[2] - vrb[2])
                            rhob = vrb[3]
                            massb = c.mf
                            if not b_fluid:
                                massb = c.mb
                            dvc = dv
                            if wp.static(MDBC2):
                                # mDBC2 (physics/boundary_mdbc.py): viscosity with the wall's
                                # tangential velocity (continuity with its own: 0 or the motion),
                                # no mass for a wall particle whose ghost node is out of the fluid
                                if a_fluid and (not b_fluid):
                                    dv = va - tangvel[j]
                                    if bmode[j] == wp.uint8(2):
                                        massb = 0.0
                                    if wp.static(NOPEN):
                                        npt = no_penetration_pair(c.dp, r, dr, normal[j] * 2.0,
                                                                  va - motvel[j])
                                        npsum += wp.spatial_top(npt)
                                        npcount += wp.spatial_bottom(npt)
                            dot_vr = wp.dot(dv, dr)
                            viscdt = wp.max(viscdt, dot_vr / (rr2 + c.eta2))
                            b_float = False
                            if wp.static(FLOAT):
                                if b_fluid:
                                    if int(ptype[j]) == 2:
                                        b_float = True
                                        massb = ft_mass[int(mk[j])]
                            volb = massb / rhob
                            csum += volb * wp.dot(dvc, grad)
                            if not a_fluid:
                                continue
                            prb = press[j]
                            pab = (pra + prb) / (rhoa * rhob)
                            if wp.static(TENSILE):
                                fab = kernel_w(r, h, KER, DIM) / c.wdeltap
                                fab = fab * fab
                                pab += fab * fab * (tensa + tensile_share(prb, rhob))
                            if wp.static(VISCO == 1):
                                alpha = c.visco
                                if not b_fluid:
                                    alpha = c.visco * c.visco_bf
                                pab += pi_ab(alpha, c.cs0, h, c.eta2, dot_vr, rr2, rhoa, rhob)
                            acc -= (massb * pab) * grad
                            rdotgrad = fac * rr2
                            if wp.static(VISCO >= 2):
                                nu = c.visco
                                if not b_fluid:
                                    nu = c.visco * c.visco_bf
                                acc += laminar_pair(nu, massb, rdotgrad, rhoa, rhob, rr2,
                                                    c.eta2, dv)
                            if wp.static(SPS):
                                gvel += wp.outer(volb * (-dv), grad)
                                taub = wp.spatial_vector()
                                if b_fluid:
                                    taub = tau[j]
                                acc += massb * tau_dot(taua + taub, grad)
                            if wp.static(DDT > 0):
                                use_ddt = True
                                if wp.static(FLOAT):
                                    # floating neighbour: DDT 1 off for a when m_b <= 1.2 m_f
                                    # (DELTA_HEAVYFLOATING), DDT 2/3 skip the pair
                                    if b_float:
                                        use_ddt = False
                                        if wp.static(DDT == 1):
                                            if massb <= c.mf * 1.2:
                                                noddt = 1
                                            else:
                                                use_ddt = True
                                if b_fluid:
                                    # z_a - z_b = r_ab,z
                                    if use_ddt:
                                        ddts += ddt_pair(DDT, rhoa, rhob, massb, rdotgrad, rr2,
                                                         c.eta2, dr[2], 0.0, c.rho0, c.ddtgz,
                                                         c.inv_gamma)
                                elif wp.static(MDBC and DDT == 1):
                                    # mDBC: the boundary pairs count in DDT 1
                                    # (physics/boundary_mdbc.py)
                                    ddts += ddt_pair(DDT, rhoa, rhob, massb, rdotgrad, rr2,
                                                     c.eta2, dr[2], 0.0, c.rho0, c.ddtgz,
                                                     c.inv_gamma)
                                else:
                                    has_bound = 1
                            if wp.static(SHIFT > 0):
                                use = b_fluid
                                if wp.static(FLOAT and SHIFT == 1):
                                    if b_float:
                                        noshift = 1
                                if not b_fluid:
                                    if wp.static(SHIFT == 1):
                                        noshift = 1
                                    if wp.static(SHIFT == 2):
                                        if int(ptype[j]) == 0:
                                            noshift = 1
                                        use = True
                                    if wp.static(SHIFT == 3):
                                        use = True
                                if use:
                                    gradc += volb * grad
                                    divr -= volb * rdotgrad
        if viscdt > 0.0:
            reduce_max(fmax, 2, i, viscdt)
        if not a_fluid:
            ace[i] = wp.vec3(0.0, 0.0, 0.0)
            arho[i] = rhoa * csum
            if wp.static(SHIFT > 0):
                shift[i] = wp.vec3(0.0, 0.0, 0.0)
            if wp.static(SPS):
                tau_new[i] = wp.spatial_vector()
            return
        d = rhoa * csum
        if wp.static(FLOAT):
            if a_float:
                noddt = 1
                noshift = 1
        if wp.static(DDT > 0):
            if noddt == 0:
                if wp.static(DDT == 3):
                    d += c.ddt_khc * ddts
                else:
                    if has_bound == 0:
                        d += c.ddt_khc * ddts
        if wp.static(DIM == 2):
            acc = wp.vec3(acc[0], 0.0, acc[2])
        ace[i] = acc
        arho[i] = d
        if wp.static(NOPEN):
            nopen[i] = no_penetration_velocity(npsum, npcount)
        reduce_max(fmax, 0, i, wp.length(acc))
        if wp.static(SHIFT > 0):
            s = wp.vec3(0.0, 0.0, 0.0)
            if noshift == 0:
                s = shift_phi(divr, c.shift_tfs, DIM) * gradc
                if wp.static(DIM == 2):
                    s = wp.vec3(s[0], 0.0, s[2])
            shift[i] = s
        if wp.static(SPS):
            if a_float:
                tau_new[i] = wp.spatial_vector()
            else:
                tau_new[i] = sps_tau(gvel, rhoa, c.sps_smag, c.sps_blin, DIM)

    _CACHE[key] = interact
    return interact

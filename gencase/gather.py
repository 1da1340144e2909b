"""The particles of a case in GenCase's idp order: gathered from the node grid and the
particles drawn off it, one block per mk code, with the hydrostatic depth of every fluid
particle (along gravity, tilted gravity combining the runs along x, y and z)."""

from __future__ import annotations

from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from sphsolver.io import TYPE_FLUID, MkBlock

from .draw_solids import settle_free_lids
from .free_order import free_order
from .grid import FREE_COVERED


@dataclass
class _GatherExtent:
    """What gathering the particles accumulates: the particles' extent [m] (3,), the depth
    arrays of the fluid blocks [m] and the fluid's lowest node and top [m]."""
    lim_lo: np.ndarray = field(default_factory=lambda: np.full(3, np.inf))
    lim_hi: np.ndarray = field(default_factory=lambda: np.full(3, -np.inf))
    depth_parts: list = field(default_factory=list)
    zmin_f: float = np.inf
    ztop_f: float = -np.inf


class ParticleGathering:
    """Part of :class:`gencase.build.Case`: the particle arrays from the drawn canvas."""

    def gather(self):
        """Particles in GenCase's idp order, with the depth of every fluid particle.
        Vectorised over the grid: one pass per mk code, no sort of the particles."""
        settle_free_lids(self.canvas, self.interp.free_points)
        g = self.canvas.all_grids()[0]
        flat = g.codes.ravel()
        counts = np.bincount(flat, minlength=1)
        free = {}
        for pts, code in self.interp.free_points:
            if len(pts):
                free.setdefault(int(code), []).append(pts)
        allcodes, per, total = self._particle_counts(counts, free)
        col_idx, depth_nodes, depth_of_col = self._fluid_depths(g, counts, flat)
        self.pos = np.empty((total, 3), dtype=np.float64)
        self.mk = np.empty(total, dtype=np.uint16)
        self.type = np.empty(total, dtype=np.uint8)
        self.mk_blocks = []
        acc = _GatherExtent()
        begin = 0
        for c in allcodes:
            tp, mkb, mkf = self.code_type(c)
            n_grid, n_free, mult = per[c]
            n = n_grid + n_free
            if n_grid:
                self._place_grid_code(g, flat, c, tp, begin, mult, acc,
                                      (col_idx, depth_nodes, depth_of_col))
            if n_free:
                self._place_free_code(g, np.vstack(free[c]), tp, begin + n_grid, acc)
            self.mk[begin:begin + n] = c
            self.type[begin:begin + n] = tp
            self.mk_blocks.append(MkBlock(mk=c, type=tp, begin=begin, count=n,
                                          mkbound=mkb, mkfluid=mkf))
            begin += n
        self.limits = (acc.lim_lo, acc.lim_hi)
        self.idp = np.arange(total, dtype=np.uint32)
        self.vel = np.zeros((total, 3), dtype=np.float32)
        self.rho = np.full(total, self.rhop0, dtype=np.float32)
        self.depth = (np.concatenate(acc.depth_parts) if acc.depth_parts
                      else np.zeros(0, np.float32))
        self.fluid_zrange = (acc.zmin_f, acc.ztop_f)
        self.canvas.release()
        self._warn_if_no_fluid()

    def _particle_counts(self, counts, free):
        """The mk codes in GenCase's block order (type, then code) and, per code, the
        particles from the grid (x2 on lattice 2), those drawn off it, the multiplicity."""
        fc = self.fluidcount
        present = [int(c) for c in np.flatnonzero(counts) if 0 < c < FREE_COVERED]
        allcodes = sorted(set(present) | set(free), key=lambda c: (self.code_type(c)[0], c))
        per = {}
        total = 0
        for c in allcodes:
            kind = "fluid" if c <= fc else "bound"
            mult = 2 if self.lattice[kind] == 2 else 1
            n_grid = int(counts[c]) * mult if c < len(counts) else 0
            n_free = sum(len(p) for p in free.get(c, []))
            per[c] = (n_grid, n_free, mult)
            total += n_grid + n_free
        return allcodes, per, total

    def _fluid_depths(self, g, counts, flat):
        """Column nodes (fluid and floating, flat indices, sorted), their depth in nodes (for
        hswl) and in m (float32) along gravity: the depth below the top of each vertical
        run, or with tilted gravity the runs along x, y, z combined."""
        fc = self.fluidcount
        column = np.zeros(max(len(counts), 1), dtype=bool)
        column[1:min(fc, len(counts) - 1) + 1] = True
        for mkb in self.floating_mkbound:
            cc = mkb + fc + 1
            if cc < len(column):
                column[cc] = True
        col_idx = np.flatnonzero(column[flat])
        depth_nodes, _ = self._column_depth(g, col_idx, flat)
        depth_of_col = depth_nodes.astype(np.float32) * np.float32(g.dp)
        ghat = self.gravity / max(np.linalg.norm(self.gravity), 1e-300)
        self._gz = 1.0 if not (ghat[0] or ghat[1]) else 1e300   # hswl from z runs only
        if abs(ghat[0]) > 0 or abs(ghat[1]) > 0:
            # tilted gravity (33_constants): GenCase combines the distances to the end of
            # the run along +x, +y and +z, each times |g_axis|/|g|
            dz = depth_of_col.astype(np.float64) * abs(ghat[2])
            tot = dz * dz
            for ax in (0, 1):
                if ghat[ax] != 0:
                    tot = tot + (self._axis_depth(g, column, ax) * abs(ghat[ax])) ** 2
            depth_of_col = np.sqrt(tot)
        return col_idx, depth_nodes, depth_of_col

    def _axis_depth(self, g, column, ax):
        """Depth in m of every column node along axis `ax`, in the order of the column
        nodes' flat indices of the grid's own layout."""
        codes = g.codes
        cm = np.moveaxis(column[codes], ax, 2)
        cc = np.moveaxis(codes, ax, 2)
        turned = SimpleNamespace(codes=cc, dp=g.dp)
        cflat = np.ascontiguousarray(cc).ravel()
        cidx = np.flatnonzero(np.ascontiguousarray(cm).ravel())
        dax, _ = self._column_depth(turned, cidx, cflat)
        dax = dax.astype(np.float64) * g.dp
        u = np.unravel_index(cidx, cc.shape)
        orig = [None, None, None]
        rest = [d for d in range(3) if d != ax]
        orig[rest[0]], orig[rest[1]], orig[ax] = u[0], u[1], u[2]
        oflat = np.ravel_multi_index(orig, codes.shape)
        return dax[np.argsort(oflat)]

    def _place_grid_code(self, g, flat, c, tp, begin, mult, acc, depths):
        """Positions of the grid nodes of code `c` from `begin` on (two per node on lattice
        2), in chunks; the extent, and the depths and z range of fluid."""
        col_idx, depth_nodes, depth_of_col = depths
        shape = g.codes.shape
        nz_ = shape[2]
        idx_all = np.flatnonzero(flat == c)
        chunk = 1 << 21
        for c0 in range(0, idx_all.size, chunk):
            idx = idx_all[c0:c0 + chunk]
            o = begin + c0 * mult
            sub = self.pos[o:o + idx.size * mult]
            iz = idx % nz_
            rest = idx // nz_
            iy = rest % shape[1]
            ix = rest // shape[1]
            del rest
            if mult == 1:
                sub[:, 0] = g.origin[0] + ix * g.dp
                sub[:, 1] = g.origin[1] + iy * g.dp
                sub[:, 2] = g.origin[2] + iz * g.dp
            else:
                off = np.full(3, 0.25 * g.dp)
                if self.dim == 2:
                    off[1] = 0.0
                v = sub.reshape(-1, 2, 3)
                for a, ka in enumerate((ix, iy, iz)):
                    base = g.origin[a] + ka * g.dp
                    v[:, 0, a] = base - off[a]
                    v[:, 1, a] = base + off[a]
            for a, ka in enumerate((ix, iy, iz)):
                ext = g.dp * (0.25 if mult == 2 and not (a == 1 and self.dim == 2) else 0)
                acc.lim_lo[a] = min(acc.lim_lo[a], g.origin[a] + ka.min() * g.dp - ext)
                acc.lim_hi[a] = max(acc.lim_hi[a], g.origin[a] + ka.max() * g.dp + ext)
            if tp == TYPE_FLUID:
                j = np.searchsorted(col_idx, idx)
                d = depth_of_col[j]
                if mult == 2:
                    d = np.repeat(d, 2)
                acc.depth_parts.append(d)
                acc.zmin_f = min(acc.zmin_f, g.origin[2] + iz.min() * g.dp)
                top_k = iz + (depth_nodes[j] if self._gz == 1.0 else 0)
                acc.ztop_f = max(acc.ztop_f, float(g.origin[2] + top_k.max() * g.dp))

    def _place_free_code(self, g, fp, tp, start, acc):
        """Particles drawn off the lattice, from `start` on, in GenCase's order."""
        fp = fp[free_order(fp)]
        self.pos[start:start + len(fp)] = fp
        acc.lim_lo = np.minimum(acc.lim_lo, fp.min(0))
        acc.lim_hi = np.maximum(acc.lim_hi, fp.max(0))
        if tp == TYPE_FLUID:
            acc.depth_parts.append(np.zeros(len(fp), dtype=np.float32))
            acc.zmin_f = min(acc.zmin_f, float(fp[:, 2].min()))
            acc.ztop_f = max(acc.ztop_f, float(fp[:, 2].max()))

    def _warn_if_no_fluid(self):
        ex = self.root.find("execution")
        sp = ex.find("special") if ex is not None else None
        has_inout = sp is not None and sp.find("inout") is not None
        if not self.depth.size and not has_inout:
            # GenCase builds such a case (floating bodies or walls only) with a warning
            self.warn(f"{self.file}: the case produces no fluid particle (GenCase builds it "
                      "too; draw fluid with <setmkfluid> and a shape or a fill inside the "
                      "<definition> domain to simulate a flow)")

    def _column_depth(self, g, col_idx, flat):
        """For the sorted flat indices of the column nodes (fluid and floating): the depth
        below the top of their contiguous vertical run; a run ending under another drawn
        node (a lid) reaches that node (25_overdraw_void, 39_floating)."""
        nz_ = g.codes.shape[2]
        if col_idx.size == 0:
            return np.zeros(0), np.zeros(0)
        brk = np.ones(col_idx.size, dtype=bool)
        brk[1:] = (np.diff(col_idx) != 1) | (col_idx[1:] % nz_ == 0)
        run = np.cumsum(brk) - 1
        starts = np.flatnonzero(brk)
        ends = np.append(starts[1:], col_idx.size) - 1
        end_idx = col_idx[ends]
        above = end_idx + 1
        has_above = (above % nz_) != 0
        lid = np.zeros(end_idx.size, dtype=bool)
        lid[has_above] = flat[above[has_above]] > 0
        top = (end_idx % nz_) + lid
        depth = (top[run] - col_idx % nz_).astype(np.int32)    # in nodes (exact)
        return depth, None

"""Initial velocities and densities of a case as GenCase and DualSPHysics set them:
``<initials>``, ``<special><initialize><fluidvelocity>`` (uniform, linear, parabolic
profiles), density by depth and the rotation of a fluid block (``rotate_axis``)."""

from __future__ import annotations

import math

import numpy as np

from sphsolver.errors import closest_name
from sphsolver.io import TYPE_FLUID

from . import shapes


class InitialState:
    """Part of :class:`gencase.build.Case`: initial conditions of the particles."""

    def initials(self, casedef):
        ini = casedef.find("initials")
        if ini is None:
            return
        for v in ini.children:
            if v.tag not in ("velocity", "rhopgradient", "densityuniform", "densitydepth",
                             "rotateaxis"):
                raise self.err(v, f"<initials><{v.tag}> is not supported by this gencase",
                               "supported: velocity (uniform, velocity2, velocity3), "
                               "densitydepth, densityuniform, rotateaxis")
            if v.tag == "densitydepth":
                self.density_depth(v)
                continue
            if v.tag == "densityuniform":
                mkf = int(self.val(v, "mkfluid", 0))
                sel = (self.mk == mkf + 1) & (self.type == TYPE_FLUID)
                self.rho[sel] = np.float32(self.val(v, "rhop", self.rhop0))
                continue
            if v.tag == "rotateaxis":
                self.rotate_axis(v)
                continue
            if v.tag != "velocity":
                continue
            if not self.flag(v, "active", True):
                continue
            mkf = self.val(v, "mkfluid")
            if mkf is None:
                raise self.err(v, "<velocity> has no mkfluid", 'mkfluid="N"')
            sel = self.mk == int(mkf) + 1
            sel &= self.type == TYPE_FLUID
            op = v.find("onlypos")
            if op is not None:
                pmn = op.find("posmin")
                pmx = op.find("posmax")
                if pmn is not None:
                    sel &= np.all(self.pos >= [self.val(pmn, k, -np.inf) for k in "xyz"], axis=1)
                if pmx is not None:
                    sel &= np.all(self.pos <= [self.val(pmx, k, np.inf) for k in "xyz"], axis=1)
            dn = v.find("direction")
            if dn is None:
                vec = np.array([self.val(v, k, 0.0) for k in "xyz"])
                self.vel[sel] = vec.astype(np.float32)
                continue
            dvec = np.array([self.val(dn, k, 0.0) for k in "xyz"])
            nd = np.linalg.norm(dvec)
            dvec = dvec / nd if nd > 0 else dvec
            z = self.pos[sel, 2]
            if v.find("velocity") is not None:
                mag = np.full(z.shape, self.val(v.find("velocity"), "v", 0.0))
            elif v.find("velocity2") is not None:
                n2 = v.find("velocity2")
                v1, v2 = self.val(n2, "v", 0.0), self.val(n2, "v2", 0.0)
                z1, z2 = self.val(n2, "z", 0.0), self.val(n2, "z2", 0.0)
                mag = v1 + (v2 - v1) * (z - z1) / (z2 - z1) if z2 != z1 else np.full(z.shape, v1)
            elif v.find("velocity3") is not None:
                n3 = v.find("velocity3")
                vv = [self.val(n3, k, 0.0) for k in ("v", "v2", "v3")]
                zz = [self.val(n3, k, 0.0) for k in ("z", "z2", "z3")]
                a = np.polyfit(zz, vv, 2)
                mag = np.polyval(a, z)
            else:
                raise self.err(v, "<velocity> with <direction> needs <velocity>, "
                               "<velocity2> or <velocity3>", "see GenCase_CaseTemplate.xml")
            self.vel[sel] = (mag[:, None] * dvec[None, :]).astype(np.float32)

    def mk_filter(self, node, text):
        """DualSPHysics's JRangeFilter: '' is every value, else '1,3-5,8' (a set of ints)."""
        text = str(text).strip()
        if not text:
            return None
        out = set()
        for part in text.replace(" ", "").split(","):
            if not part:
                continue
            try:
                if "-" in part:
                    a, b = part.split("-", 1)
                    out.update(range(int(a), int(b) + 1))
                else:
                    out.add(int(part))
            except ValueError:
                raise self.err(node, f"mk filter '{text}' is not a list of numbers",
                               "a value, a list or ranges: 0, 1,3 or 2-5") from None
        return out

    def special_initialize(self):
        """<execution><special><initialize><fluidvelocity>: the initial velocity DualSPHysics
        sets at solver start (JDsInitializeOp_FluidVel), applied here to the case's initial
        state, in XML order, after <casedef><initials>.  Profiles along <direction> (made
        unitary): <velocity v> uniform, <velocity2 v v2 z z2> linear in z, <velocity3 v v2
        v3 z z2 z3> the parabola through the three points (float32 as DualSPHysics, which
        extrapolates both outside the given z).  mkfluid: '' = every fluid, a value, a list
        or ranges; <onlypos><posmin/><posmax/> limits the particles (inclusive)."""
        self.initialize_applied = []
        self.initialize_nodes = set()
        ex = self.root.find("execution")
        sp = ex.find("special") if ex is not None else None
        ini = sp.find("initialize") if sp is not None else None
        if ini is None:
            return
        if not self.flag(ini, "active", True):
            self.initialize_nodes.update(id(c) for c in ini.children)   # switched off
            return
        for fv in ini.children:
            if fv.tag != "fluidvelocity":
                continue
            self.initialize_nodes.add(id(fv))
            if not self.flag(fv, "active", True):
                continue
            self.fluid_velocity(fv)

    def fluid_velocity(self, fv):
        """One active <fluidvelocity> of special_initialize applied to self.vel."""
        f32 = np.float32
        for c in fv.children:
            if c.tag not in ("onlypos", "direction", "velocity", "velocity2", "velocity3"):
                raise self.err(c, f"unknown element <{c.tag}> in <fluidvelocity>",
                               closest_name(c.tag, ["onlypos", "direction", "velocity",
                                                    "velocity2", "velocity3"]))
        dn = fv.find("direction")
        if dn is None:
            raise self.err(fv, "<fluidvelocity> has no <direction>",
                           '<direction x="1" y="0" z="0" />')
        d = np.array([self.val(dn, k, 0.0) for k in "xyz"], dtype=f32)
        nd = f32(np.sqrt(np.sum(d * d, dtype=f32)))
        d = (d / nd).astype(f32) if nd > 0 else d
        prof = [t for t in ("velocity", "velocity2", "velocity3") if fv.find(t) is not None]
        if len(prof) > 1:
            raise self.err(fv, "several definitions for velocity in <fluidvelocity>",
                           "one of <velocity>, <velocity2>, <velocity3>")
        if not prof:
            raise self.err(fv, "<fluidvelocity> has no <velocity>",
                           '<velocity v="2" />, <velocity2 v v2 z z2 /> or '
                           '<velocity3 v v2 v3 z z2 z3 />')
        sel = self.fluid_velocity_selection(fv)
        z = self.pos[sel, 2].astype(f32)
        rec = {"mkfluid": fv.get("mkfluid", ""), "direction": d.tolist(),
               "line": fv.line}
        mag = self.velocity_profile(fv.find(prof[0]), z, rec)
        self.vel[sel] = (mag[:, None] * d[None, :]).astype(f32)
        rec["count"] = int(sel.sum())
        self.initialize_applied.append(rec)

    def fluid_velocity_selection(self, fv):
        """The fluid particles of a <fluidvelocity>: its mkfluid filter and <onlypos> box."""
        mkset = self.mk_filter(fv, self.vars.substitute(fv.get("mkfluid", ""), self.file,
                                                        fv.line))
        sel = self.type == TYPE_FLUID
        if mkset is not None:
            sel &= np.isin(self.mk.astype(np.int64) - 1, sorted(mkset))
        op = fv.find("onlypos")
        if op is not None and self.flag(op, "active", True):
            for tag, cmp, dflt in (("posmin", np.greater_equal, -np.inf),
                                   ("posmax", np.less_equal, np.inf)):
                pn2 = op.find(tag)
                if pn2 is not None:
                    lim = np.array([self.val(pn2, k, dflt) for k in "xyz"])
                    sel &= np.all(cmp(self.pos, lim), axis=1)
        return sel

    def velocity_profile(self, pn, z, rec):
        """The speed (float32) at heights ``z`` of a <velocity>, <velocity2> or <velocity3>
        node ``pn``; its coefficients go into ``rec``."""
        f32 = np.float32

        def need(k):
            v = self.val(pn, k)
            if v is None:
                raise self.err(pn, f"<{pn.tag}> has no {k}",
                               {"velocity": "v", "velocity2": "v, v2, z, z2",
                                "velocity3": "v, v2, v3, z, z2, z3"}[pn.tag])
            return f32(v)
        if pn.tag == "velocity":
            v = need("v")
            rec.update(profile="uniform", v=float(v))
            return np.full(z.shape, v, dtype=f32)
        if pn.tag == "velocity2":
            v1, v2, z1, z2 = need("v"), need("v2"), need("z"), need("z2")
            if z2 == z1:
                raise self.err(pn, "<velocity2> with z2 equal to z",
                               "two different heights z and z2")
            m2 = f32((v2 - v1) / (z2 - z1))
            b2 = f32(v1 - m2 * z1)
            rec.update(profile="linear", v=[float(v1), float(v2)], z=[float(z1), float(z2)],
                       m=float(m2), b=float(b2))
            return (m2 * z + b2).astype(f32)
        vv = [need(k) for k in ("v", "v2", "v3")]
        zz = [need(k) for k in ("z", "z2", "z3")]
        M = np.array([[zi * zi, zi, 1.0] for zi in zz], dtype=np.float64)
        if abs(np.linalg.det(M)) < 1e-300 or len({float(x) for x in zz}) < 3:
            raise self.err(pn, "<velocity3> needs three different heights",
                           "z, z2 and z3 all different")
        inv = np.linalg.inv(M).astype(f32)
        a3, b3, c3 = (f32(inv[i, 0] * vv[0] + inv[i, 1] * vv[1] + inv[i, 2] * vv[2])
                      for i in range(3))
        rec.update(profile="parabolic", v=[float(x) for x in vv],
                   z=[float(x) for x in zz], a=float(a3), b=float(b3), c=float(c3))
        return (a3 * z * z + b3 * z + c3).astype(f32)

    def density_depth(self, v):
        """<densitydepth mkfluid=k>: hydrostatic density below a given still-water level
        (<posswl>), else the automatic one GenCase always gives."""
        mkf = int(self.val(v, "mkfluid", 0))
        sel = (self.mk == mkf + 1) & (self.type == TYPE_FLUID)
        sw = v.find("posswl")
        if sw is None:
            return
        zs = self.val(sw, "z", 0.0)
        g = v.find("gravity")
        gn = float(np.linalg.norm([self.val(g, k, 0.0) for k in "xyz"])) if g is not None \
            else self.gnorm
        r0 = self.val(v.find("rhop0"), default=self.rhop0) if v.find("rhop0") is not None \
            else self.rhop0
        d = np.maximum(zs - self.pos[sel, 2], 0.0)
        self.rho[sel] = (r0 * np.power(1.0 + r0 * gn * d / self.B, 1.0 / self.gamma)).astype(np.float32)

    def rotate_axis(self, v):
        """<rotateaxis mkbound|mkfluid angle><axisp1/><axisp2/>: rotates those particles."""
        if "mkbound" in v.attrib:
            sel = self.mk == int(self.val(v, "mkbound")) + self.fluidcount + 1
        else:
            sel = self.mk == int(self.val(v, "mkfluid", 0)) + 1
        ang = self.val(v, "angle", 0.0)
        if str(v.get("anglesunits", "degrees")).lower().startswith("rad"):
            ang = math.degrees(ang)
        p1 = np.array([self.val(v.find("axisp1"), k, 0.0) for k in "xyz"])
        p2 = np.array([self.val(v.find("axisp2"), k, 0.0) for k in "xyz"])
        R = shapes.rotation_matrix(p2 - p1, ang)
        self.pos[sel] = (self.pos[sel] - p1) @ R.T + p1
        self.limits = (self.pos.min(0), self.pos.max(0))

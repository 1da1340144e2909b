#!/usr/bin/env python3
"""Writes a DualSPHysics case with an STL body, to time gencase's mesh drawing against
GenCase's: a closed torus (major radius 0.3 m, minor 0.12 m, 160 x 64 quads, 20 480
triangles, binary STL) drawn as a surface (<drawfilestl>) in an open tank of fluid,
dp 0.01 m, about 295 000 particles (18 000 of them on the torus).

usage: python bench/stl_case.py OUTDIR     -> OUTDIR/torus.stl, OUTDIR/TorusTank_Def.xml
"""

import os
import struct
import sys

import numpy as np

CASE = """<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.01">
                <pointmin x="-0.05" y="-0.05" z="-0.05" />
                <pointmax x="1.05" y="1.05" z="0.85" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom|left|right|front|back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="1" y="1" z="0.8" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawfilestl file="torus.stl" />
                    <setmkfluid mk="0" />
                    <fillbox x="0.05" y="0.05" z="0.05">
                        <modefill>void</modefill>
                        <point x="0" y="0" z="0" />
                        <size x="1" y="1" z="0.25" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.1" />
        </parameters>
    </execution>
</case>
"""


def torus_triangles(R=0.3, r=0.12, nu=160, nv=64, centre=(0.5, 0.5, 0.4)):
    """(2 nu nv, 3, 3) triangles of a closed torus about the z axis through centre."""
    u = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    v = np.linspace(0, 2 * np.pi, nv, endpoint=False)
    U, V = np.meshgrid(u, v, indexing="ij")
    P = np.stack([(R + r * np.cos(V)) * np.cos(U), (R + r * np.cos(V)) * np.sin(U),
                  r * np.sin(V)], -1) + np.asarray(centre)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    i1, j1 = (i + 1) % nu, (j + 1) % nv
    a, b, c, d = P[i, j], P[i1, j], P[i1, j1], P[i, j1]
    return np.stack([np.stack([a, b, c], -2), np.stack([a, c, d], -2)], 2).reshape(-1, 3, 3)


def write_stl(path, tris):
    with open(path, "wb") as f:
        f.write(b"torus".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            n = np.cross(t[1] - t[0], t[2] - t[0])
            n /= np.linalg.norm(n)
            f.write(struct.pack("<12fH", *n, *t.ravel(), 0))


def main(argv=None):
    out = (argv or sys.argv[1:] or ["."])[0]
    os.makedirs(out, exist_ok=True)
    write_stl(os.path.join(out, "torus.stl"), torus_triangles())
    with open(os.path.join(out, "TorusTank_Def.xml"), "w") as f:
        f.write(CASE)
    print(os.path.join(out, "TorusTank_Def.xml"))


if __name__ == "__main__":
    main()

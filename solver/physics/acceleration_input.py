"""External accelerations imposed on blocks of particles (``<special><accinputs>``,
_FmtXML_AccInput.xml), as DualSPHysics v5.4's ``JDsAccInput`` applies them: the
acceleration of a non-inertial frame (a tank shaken or rolled in an experiment) felt by the
fluid of ``mkfluid`` (a number or a list of ranges "1-3,5") or by the floating bodies of
``mkbound``.

Per ``<accinput>``: ``<time start end>`` [s] (default the whole run; active for
start <= t <= end), ``<acccentre>`` c [m], ``<globalgravity value>`` (false: the particles do
not feel the case's gravity g while the input is active), and the accelerations of the frame
in time, ``<acctimes><timevalue time linx liny linz angx angy angz/>`` (missing values 0) or
``<acctimesfile value>`` (a data file of the same 7 columns, ``physics/motion_files.py``):
linear A(t) [m/s^2] and angular alpha(t) [rad/s^2], linear between rows at the absolute
time t, held outside them.  The frame's velocities are integrated from the rows as
JDsAccInput::ComputeVelocity does (V_0 = W_0 = 0, V_k = V_{k-1} + A_k (t_k - t_{k-1}), the same
for W) and interpolated like the accelerations.

With r = x - c, v the particle velocity, the acceleration added to the particle's at the
time t^n of the step's start (predictor and corrector alike, as DualSPHysics samples it in
PreInteraction_Forces):
    a += A - (g if not globalgravity) + alpha x r + W x (W x r) + C
    C = 2 (W_y v_z - W_z (v_y - V_y), W_z v_x - W_x (v_z - V_z), W_x v_y - W_y (v_x - V_x))
(the Coriolis term 2 W x (v - V) with the frame velocity V subtracted in the components
JDsAccInput subtracts it from); the angular terms only while alpha != 0.  The added
acceleration also enters max|a| of the time step (with the interaction's own maximum).
Floating bodies: added to their particles' accelerations, so it enters the body's force sum.

GPU shape: the tables live on the device; one kernel per interaction reads t from the
control words; no host synchronisation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import warp as wp

from ..errors import InputError
from ..interaction import reduce_max
from . import motion_files as mf

TYPE_FLOATING, TYPE_FLUID = 2, 3
COLUMNS = ("time", "linx", "liny", "linz", "angx", "angy", "angz")


@wp.struct
class AccInput:
    t_start: wp.float64
    t_end: wp.float64
    centre: wp.vec3d
    gravity_on: int
    r0: int          # rows [r0, r1) of the tables
    r1: int


@dataclass
class AccTables:
    """Host tables (rows of all inputs): times (R,) s, acc_lin (R, 3) m/s^2, acc_ang (R, 3)
    rad/s^2, vel_lin (R, 3) m/s, vel_ang (R, 3) rad/s; inputs: list of AccInput;
    mk_to_input (65536,) int32 (-1: none); lines: a description per input."""

    times: np.ndarray
    acc_lin: np.ndarray
    acc_ang: np.ndarray
    vel_lin: np.ndarray
    vel_ang: np.ndarray
    inputs: list
    mk_to_input: np.ndarray
    lines: list


def _active(node) -> bool:
    return str(node.get("active", "true")).strip().lower() not in ("false", "0")


def _mk_values(text: str, line: int) -> list:
    """'1-3,5' -> [1, 2, 3, 5] (JRangeFilter)."""
    out = []
    try:
        for part in str(text).split(","):
            part = part.strip()
            if "-" in part[1:]:
                a, b = part.split("-", 1)
                out += list(range(int(a), int(b) + 1))
            elif part:
                out.append(int(part))
    except ValueError:
        raise InputError(f"mk list '{text}' is not numbers and ranges", line=line,
                         valid='mkfluid="0" or mkfluid="1-3,5"') from None
    if not out:
        raise InputError(f"mk list '{text}' is empty", line=line, valid='mkfluid="0"')
    return out


def _rows(ele, folder) -> np.ndarray:
    """(R, 7) rows: time, linear and angular acceleration."""
    if ele.find("acctimes") is not None and ele.find("acctimesfile") is not None:
        raise InputError("<accinput> has both <acctimes> and <acctimesfile>", line=ele.line,
                         valid="one of them")
    if ele.find("acctimes") is not None:
        rows = []
        for tv in ele.find("acctimes").findall("timevalue"):
            try:
                rows.append([float(tv.get(k, 0.0)) if k != "time" else float(tv.get("time"))
                             for k in COLUMNS])
            except (TypeError, ValueError):
                raise InputError("<timevalue> needs a time and numbers " + ", ".join(COLUMNS[1:]),
                                 line=tv.line, valid='<timevalue time="0" linx="0"/>') from None
        if len(rows) < 2:
            raise InputError(f"<acctimes> has {len(rows)} <timevalue>", line=ele.line,
                             valid="at least two")
        table = np.array(rows, np.float64)
        mf.check_times(table[:, 0], f"<acctimes> (line {ele.line})")
        return table
    f = ele.find("acctimesfile")
    if f is None:
        raise InputError("<accinput> has neither <acctimes> nor <acctimesfile>", line=ele.line,
                         valid='<acctimesfile value="acc.csv"/>')
    path = mf.resolve(f.get("value"), folder, f.line)
    table = mf.read_table(path, len(COLUMNS))
    mf.check_times(table[:, 0], path)
    return table


def parse_accinputs(node, mk_blocks, folder: str) -> AccTables | None:
    """The inputs of an ``<accinputs>`` XmlNode (None when it is inactive or empty)."""
    if node is None or not _active(node):
        return None
    names = {"time", "acccentre", "globalgravity", "acctimes", "acctimesfile"}
    fluid_mk = {b.mkfluid: b for b in mk_blocks if int(b.type) == TYPE_FLUID}
    float_mk = {b.mkbound: b for b in mk_blocks if int(b.type) == TYPE_FLOATING}
    mk_to_input = np.full(65536, -1, np.int32)
    times, lin, ang, vlin, vang, inputs, lines = [], [], [], [], [], [], []
    nrows = 0
    for ele in node.children:
        if ele.tag != "accinput":
            raise InputError(f"<{ele.tag}> in <accinputs> is not known", line=ele.line,
                             valid="<accinput mkfluid=...>")
        if not _active(ele):
            continue
        for c in ele.children:
            if c.tag not in names:
                raise InputError(f"<accinput><{c.tag}> is not known", line=c.line,
                                 valid=", ".join(sorted(names)))
        bound = ele.get("mkbound") is not None
        if bound == (ele.get("mkfluid") is not None):
            raise InputError("<accinput> needs one of mkfluid or mkbound", line=ele.line,
                             valid='mkfluid="0"')
        mks = _mk_values(ele.get("mkbound" if bound else "mkfluid"), ele.line)
        table = _rows(ele, folder)
        t = table[:, 0]
        dt = np.diff(t, prepend=t[0])
        vel = np.cumsum(table[:, 1:] * dt[:, None], axis=0)      # V_k = V_{k-1} + A_k dt_k
        vel[0] = 0.0
        k = len(inputs)
        for m in mks:
            blk = (float_mk if bound else fluid_mk).get(m)
            if blk is None:
                raise InputError(f"<accinput {'mkbound' if bound else 'mkfluid'}={m}>: no "
                                 f"{'floating body' if bound else 'fluid'} of that number",
                                 line=ele.line, valid="an mkfluid of the case, or the mkbound "
                                 "of a floating body")
            if mk_to_input[blk.mk] >= 0:
                raise InputError(f"two inputs for {'mkbound' if bound else 'mkfluid'}={m}",
                                 line=ele.line, valid="one <accinput> per mk")
            mk_to_input[blk.mk] = k
        s = AccInput()
        s.t_start = mf.child_number(ele, "time", "start", 0.0)
        s.t_end = mf.child_number(ele, "time", "end", np.finfo(np.float64).max)
        c = ele.find("acccentre")
        s.centre = wp.vec3d(*(mf.child_number(ele, "acccentre", a, 0.0) for a in "xyz")) \
            if c is not None else wp.vec3d(0.0, 0.0, 0.0)
        g = ele.find("globalgravity")
        s.gravity_on = 1 if g is not None and \
            str(g.get("value", "")).strip().lower() in ("1", "true") else 0
        s.r0, s.r1 = nrows, nrows + len(t)
        nrows += len(t)
        inputs.append(s)
        times.append(t)
        lin.append(table[:, 1:4])
        ang.append(table[:, 4:7])
        vlin.append(vel[:, :3])
        vang.append(vel[:, 3:])
        lines.append(f"  {'mkbound' if bound else 'mkfluid'} {ele.get('mkbound' if bound else 'mkfluid')}"
                     f": {len(t)} rows {t[0]:.6g}..{t[-1]:.6g} s, active {s.t_start:.6g}.."
                     f"{s.t_end:.6g} s, centre {[float(x) for x in s.centre]} m, global gravity "
                     f"{'on' if s.gravity_on else 'off'}")
    if not inputs:
        return None
    cat = np.concatenate
    return AccTables(times=cat(times), acc_lin=cat(lin), acc_ang=cat(ang), vel_lin=cat(vlin),
                     vel_ang=cat(vang), inputs=inputs, mk_to_input=mk_to_input, lines=lines)


@wp.kernel
def add_acceleration_input(inputs: wp.array(dtype=AccInput), mk_to_input: wp.array(dtype=wp.int32),
                           times: wp.array(dtype=wp.float64), acc_lin: wp.array(dtype=wp.vec3d),
                           acc_ang: wp.array(dtype=wp.vec3d), vel_lin: wp.array(dtype=wp.vec3d),
                           vel_ang: wp.array(dtype=wp.vec3d), gravity: wp.vec3,
                           ictl: wp.array(dtype=wp.int32), tctl: wp.array(dtype=wp.float64),
                           pos: wp.array(dtype=wp.vec3d), vel: wp.array(dtype=wp.vec3),
                           ptype: wp.array(dtype=wp.uint8), mk: wp.array(dtype=wp.uint16),
                           ace: wp.array(dtype=wp.vec3), fmax: wp.array(dtype=wp.int32)):
    """a += the frame acceleration of the particle's input (module docstring) at t^n."""
    i = wp.tid()
    if ictl[1] != 0 or i >= ictl[0]:
        return
    tp = int(ptype[i])
    if tp != 2 and tp != 3:
        return
    k = mk_to_input[int(mk[i])]
    if k < 0:
        return
    s = inputs[k]
    t = tctl[0]
    if t < s.t_start or t > s.t_end:
        return
    a = wp.vec3d(ace[i]) + mf.table_value(times, acc_lin, s.r0, s.r1, t)
    if s.gravity_on == 0:
        a = a - wp.vec3d(gravity)
    al = mf.table_value(times, acc_ang, s.r0, s.r1, t)
    zero = wp.float64(0.0)
    if al[0] != zero or al[1] != zero or al[2] != zero:
        w = mf.table_value(times, vel_ang, s.r0, s.r1, t)
        vf = mf.table_value(times, vel_lin, s.r0, s.r1, t)
        r = pos[i] - s.centre
        v = wp.vec3d(vel[i])
        two = wp.float64(2.0)
        a = a + wp.cross(al, r) + wp.cross(w, wp.cross(w, r))
        a = a + wp.vec3d(two * w[1] * v[2] - two * w[2] * (v[1] - vf[1]),
                         two * w[2] * v[0] - two * w[0] * (v[2] - vf[2]),
                         two * w[0] * v[1] - two * w[1] * (v[0] - vf[0]))
    af = wp.vec3(a)
    ace[i] = af
    reduce_max(fmax, 0, i, wp.length(af))


class AccelerationInput:
    """The device tables of the inputs; ``launch`` after each interaction."""

    def __init__(self, tables: AccTables, device):
        self.tables = tables
        self.device = device
        v3 = lambda a: wp.array(np.asarray(a, np.float64).reshape(-1, 3), dtype=wp.vec3d,
                                device=device)
        self.inputs = wp.array(tables.inputs, dtype=AccInput, device=device)
        self.mk_to_input = wp.array(tables.mk_to_input, dtype=wp.int32, device=device)
        self.times = wp.array(tables.times, dtype=wp.float64, device=device)
        self.acc_lin, self.acc_ang = v3(tables.acc_lin), v3(tables.acc_ang)
        self.vel_lin, self.vel_ang = v3(tables.vel_lin), v3(tables.vel_ang)

    def launch(self, sim):
        wp.launch(add_acceleration_input, dim=sim.capacity,
                  inputs=[self.inputs, self.mk_to_input, self.times, self.acc_lin, self.acc_ang,
                          self.vel_lin, self.vel_ang, sim.consts.gravity, sim.ictl, sim.tctl,
                          sim.p.pos, sim.p.vel, sim.p.type, sim.p.mk, sim.d.ace,
                          sim.fmax_bits], device=self.device)

    def describe(self) -> list:
        return [f"Acceleration inputs: {len(self.tables.inputs)}"] + self.tables.lines

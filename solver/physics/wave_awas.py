"""AWAS: active wave absorption on a piston (``<piston><awas_zsurf>``, DualSPHysics
``JWaveAwasZsurf``; _FmtXML_WavePaddlesAwas.xml; Altomare et al. 2017, "Long-crested wave
generation and absorption for SPH-based DualSPHysics model", Coastal Eng. 127, 37-54, section
2.3; Schaeffer & Klopman 2000, "Review of multidirectional active wave absorption methods",
J. Waterw. Port Coast. Ocean Eng. 126(2)).

A free-surface gauge in front of the piston measures the elevation eta_M(t) [m] (above the
still-water level ``swl``) with the ``swl`` gauge of :mod:`gauges` on the vertical line
x = X0 + ``gaugex`` + X(t) (X0: the front of the piston particles at rest, X(t): the paddle
displacement) from ``gaugezmin`` to ``gaugezmax`` every ``gaugedp`` * dp.  The target
elevation eta_T(t) [m] is the regular wave of the paddle (:func:`wave_theory.regular_wave`,
of order ``elevation``) at the distance X(t) + ``gaugex`` from the piston's rest position:
    theta = omega (t - start) - k (X(t) + gaugex) + phi.
Linear long-wave
theory gives the velocity of the reflected wave to absorb
    U_R(t) = sqrt(g / d) (eta_M(t) - eta_T(t))                          [m/s]
and the paddle velocity and position over a step [t, t + dt] are
    U_C(t + dt) = U_I(t) - U_R,     U_I = dX_I/dt the generation velocity
    X(t + dt) = X(t) + U_C(t + dt) dt                                   [m]
where U_R is taken from eta_M of the fluid at t + dt (measured after the particle update and
before the motion, with the piston still at X(t), as DualSPHysics's gauge system between
ComputeStep and RunMotion) and eta_T at (t, X(t)).
with the acceleration (U_C(t + dt) - U_C(t)) / dt limited to +-``limitace`` * A omega^2
(A omega^2: the peak acceleration of the generation motion, A its amplitude) when
``limitace`` > 0.  For steps starting before ``startawas`` (default start + ramp * T; an
earlier value is an error) the piston follows the generation motion X_I(t).  These
conventions reproduce DualSPHysics 5.4.355's per-step AWAS output (AWASFreeSurfStep_*.csv,
savedata 3) to 2e-6 m over 1800 steps (tests/solver/test_wave_awas.py).

Not implemented: the drift correction (``<correction coefstroke= coefperiod= powerfunc=>``,
which pushes the piston back to its mean position with a power function); it is refused
(exit 2) rather than left out silently.  The state (:class:`AwasState`) is what a restart
must carry.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from . import wave_theory as wt

_OPTIONS = {"startawas", "swl", "elevation", "gaugex", "gaugey", "gaugezmin", "gaugezmax",
            "gaugedp", "coefmasslimit", "savedata", "limitace", "correction"}


@dataclass
class AwasConfig:
    """The ``<awas_zsurf>`` settings of one piston (SI units)."""

    start: float          # s, first time the correction acts
    swl: float            # m, still-water level
    order: int            # 1 or 2, order of the target elevation
    gauge_x: float        # m, gauge distance in front of the piston
    gauge_y: float        # m
    gauge_zmin: float | None   # m (None: the domain limit)
    gauge_zmax: float | None   # m
    gauge_dp: float       # -, the gauge's point spacing over dp
    limit_ace: float      # -, factor on the peak generation acceleration (0: no limit)


@dataclass
class AwasState:
    """What AWAS carries from step to step (and in a restart)."""

    position: float       # m, paddle displacement X(t)
    velocity: float       # m/s, paddle velocity U_C(t)


def parse_awas(node, paddle, dp: float) -> AwasConfig:
    """The AwasConfig of an ``<awas_zsurf>`` XmlNode of a regular piston ``paddle``."""
    from .wave_paddle import value
    for c in node.children:
        if c.tag.startswith("_"):
            continue
        if c.tag not in _OPTIONS:
            raise InputError(f"<awas_zsurf><{c.tag}> is not a known option", line=c.line,
                             valid="options: " + ", ".join(sorted(_OPTIONS)))
        if c.tag == "correction":
            raise InputError("<awas_zsurf><correction>: the AWAS drift correction is not "
                             "supported", line=c.line, valid="remove it (or rename it "
                             "<_correction>)")
    ramp_end = paddle.start + paddle.ramp * paddle.period
    start = value(node, "startawas", default=ramp_end)
    if start < ramp_end - 1e-12:
        raise InputError(f"<awas_zsurf><startawas value=\"{start:g}\"> is before the end of "
                         "the ramp", line=node.line, valid=f"a time >= {ramp_end:g} s")
    order = int(value(node, "elevation", default=2.0))
    if order not in (1, 2):
        raise InputError(f"<awas_zsurf><elevation value=\"{order}\"> is not 1 or 2",
                         line=node.line, valid="1 (first order) or 2 (second order)")
    zmin = node.find("gaugezmin")
    zmax = node.find("gaugezmax")
    return AwasConfig(
        start=start, swl=value(node, "swl", what="the still-water level in m"), order=order,
        gauge_x=value(node, "gaugex", default=5.0 * dp), gauge_y=value(node, "gaugey",
                                                                        default=0.0),
        gauge_zmin=None if zmin is None else value(node, "gaugezmin"),
        gauge_zmax=None if zmax is None else value(node, "gaugezmax"),
        gauge_dp=value(node, "gaugedp", default=0.1),
        limit_ace=value(node, "limitace", default=2.0))


def target_elevation(paddle, cfg: AwasConfig, t: float, position: float) -> float:
    """eta_T [m] at time t [s] for the paddle displacement ``position`` [m]."""
    x = position + cfg.gauge_x
    theta = paddle.omega * (t - paddle.start) - paddle.k * x + paddle.phase
    eta = wt.regular_wave(paddle.height, paddle.period, paddle.depth, paddle.k, theta, 0.0,
                          paddle.ramp_factor(t - paddle.start))
    return float(eta[0] if cfg.order == 1 else eta[1])


def generation_velocity(paddle, t: float) -> float:
    """U_I(t) [m/s], the rate of the generation displacement X_I(t) (after the ramp)."""
    th = paddle.omega * (t - paddle.start) + paddle.phase
    return paddle.omega * (paddle.amplitude * math.cos(th)
                           + 2.0 * paddle.amplitude2 * math.cos(2.0 * th))


def awas_step(paddle, cfg: AwasConfig, state: AwasState, t: float, dt: float,
              eta_measured: float) -> AwasState:
    """The state at t + dt [s] from the state at t and the elevation eta_M [m] measured at
    the gauge after the particle update of the step (t >= cfg.start)."""
    eta_target = target_elevation(paddle, cfg, t, state.position)
    u_reflected = math.sqrt(paddle.gravity / paddle.depth) * (eta_measured - eta_target)
    u_new = generation_velocity(paddle, t) - u_reflected
    if cfg.limit_ace > 0:
        a_max = cfg.limit_ace * paddle.amplitude * paddle.omega ** 2
        ace = min(a_max, max(-a_max, (u_new - state.velocity) / dt))
        u_new = state.velocity + ace * dt
    return AwasState(position=state.position + u_new * dt, velocity=u_new)

"""Irregular (long-crested) waves from a piston or a flap: ``<piston_spectrum>`` and
``<flap_spectrum>`` of ``<wavepaddles>`` (and, with the amplitudes and phases of
:mod:`wave_focused`, ``<piston_focused>``) (DualSPHysics ``JWavePaddles``/``JWaveSpectrum``;
_FmtXML_WavePaddles.xml; Altomare et al. 2017, Coastal Eng. 127, 37-54).

Spectral densities [m^2 s] of the frequency f [Hz], Hs = ``waveheight`` (significant height
Hm0), Tp = ``waveperiod`` (peak period), fp = 1 / Tp:
    Pierson-Moskowitz (Pierson & Moskowitz 1964; Bretschneider form):
        S(f) = 5/16 Hs^2 Tp^-4 f^-5 exp(-5/4 (Tp f)^-4)
    JONSWAP (Hasselmann et al. 1973; Goda 1988's normalisation with gamma = ``peakcoef``):
        S(f) = beta Hs^2 Tp^-4 f^-5 exp(-5/4 (Tp f)^-4) gamma^exp(-(Tp f - 1)^2 / (2 sigma^2))
        beta = 0.0624 / (0.230 + 0.0336 gamma - 0.185 / (1.9 + gamma)),
        sigma = 0.07 (f <= fp), 0.09 (f > fp)
(the constants DualSPHysics 5.4 uses: its ``_Energy.csv`` is reproduced to 1e-12).
Frequency range: the multiples of 0.005 Hz (0 included) at or below the two frequencies where
S falls to 1 % of S(fp) (fmin the one below fp, fmax the one above), fmax at most 5 Hz (as
DualSPHysics 5.4; a spectrum starting above 5 Hz is refused).  ``regular`` discretisation: N =
``waves`` bins of width df = (fmax - fmin) / N, component i at the bin centre
f_i = fmin + (i + 1/2) df with amplitude a_i = sqrt(2 S(f_i) df) [m] (deterministic-amplitude
synthesis, Tucker et al. 1984), so that Hm0 = 4 sqrt(sum a_i^2 / 2) -> Hs as N grows.
``cosstretched`` discretisation (the cosine-stretched frequency axis of Jacobsen et al. 2012's
waves2Foam, as DualSPHysics 5.4 builds it; its _Energy.csv is reproduced to 2e-12): n + 1
points, N_low = 1 + floor((n - 1) (fp - fmin) / (fmax - fmin)) of them at or below fp,
    f_i = fmin + (fp - fmin) sin(pi i / (2 (N_low - 1)))               i = 0 .. N_low - 1
    f_(N_low-1+j) = fp + (fmax - fp) (1 - cos(pi j / (2 N_high)))      j = 1 .. N_high
(N_high = n + 1 - N_low); the components are f_0 .. f_(n-1) with df_0 = (f_1 - f_0) / 2,
df_i = (f_(i+1) - f_(i-1)) / 2 and df_(n-1) = f_n - f_(n-1) + (f_(n-1) - f_(n-2)) / 2 (their
sum is fmax - fmin), a_i = sqrt(2 S(f_i) df_i).  N_low = 1 makes DualSPHysics's frequencies
NaN: such a ``waves`` is refused with the least count that works.
``random`` discretisation (DualSPHysics 5.4's, reproduced to the printed digits): the
regular bin edges fmin + j df, j = 1 .. N - 1, each moved by (u_j - 1/2) df, u_j =
U_(37+N+j-1) below; df_i = df - df u_i + df u_(i+1) (u_0 = u_N = 1/2), f_i at the bin centres.
Random numbers (``randomseed`` is required, as in DualSPHysics; an integer 0 .. 2^32 - 1):
U_k = o_k / 2^32 with o_k the outputs of the Mersenne Twister MT19937 seeded with the seed
(:mod:`mersenne_twister`, C++'s std::mt19937); DualSPHysics 5.4 draws o_0 .. o_36 before the
phases (so for every seed, N and discretisation compared, tests/data/dualsphysics).
Phases phi_i: 0 for seed 0 (DualSPHysics's zero-phase series; U_37 .. U_(36+N) are still
drawn), else phi_i = 2 pi (1 - U_(37+i)) (a random-phase sea, Goda 2000 section 11.2): the
series of DualSPHysics 5.4 for the same seed, to 1e-12 m.

Paddle motion, with tau = t - ``start`` (held at ``duration`` when duration > 0, 0 before
start), the series time s = tau + ``serieini``, theta_i = omega_i s + phi_i, G =
``gainstroke`` and the ramp r of :mod:`wave_paddle` over ``ramptime`` seconds:
    piston: X(t) = r sum_i (G a_i / m1_i) sin theta_i                          [m]
    flap:   a(t) = r sum_i atan(G a_i / (m1_i (d - l))) sin theta_i            [rad]
with m1_i = H/S of the first-order transfer function (:mod:`wave_theory`, Biesel & Suquet
1951) at k_i from omega_i^2 = g k_i tanh(k_i d).  Theoretical elevation and velocity at
(x, z) (``<savemotion>``, ``<saveserie>``), theta_i = omega_i s - k_i x + phi_i:
    eta1 = sum_i a_i cos theta_i
    eta2 = eta1 + sum_{i != j} a_i a_j B-_ij cos(theta_i - theta_j)
    u1 = sum_i a_i omega_i cosh(k_i (z + d)) / sinh(k_i d) cos theta_i
    w1 = -sum_i a_i omega_i sinh(k_i (z + d)) / sinh(k_i d) sin theta_i
with B-_ij the difference-frequency (set-down) transfer function of Sharma & Dean 1981
(as written by Forristall 2000, J. Phys. Oceanogr. 30, eq. 5) for R_i = omega_i^2 / g:
    D-_ij = [(sqrt R_i - sqrt R_j)(sqrt R_j (k_i^2 - R_i^2) - sqrt R_i (k_j^2 - R_j^2))
             + 2 (sqrt R_i - sqrt R_j)^2 (k_i k_j + R_i R_j)]
            / [(sqrt R_i - sqrt R_j)^2 - |k_i - k_j| tanh(|k_i - k_j| d)]
    B-_ij = [(D-_ij - (k_i k_j + R_i R_j)) / sqrt(R_i R_j) + R_i + R_j] / 4
(DualSPHysics 5.4's Elevation_o2 holds these difference terms only: its series are matched
to 1e-12).  The theoretical values carry the ramp and are 0 outside [start, end].

Not supported (exit 2 naming the option): the ``stretched`` discretisation (DualSPHysics's
default, its "Energy Stretched": N bins, at most 2 (fmax - fmin) / N wide, of about equal
energy; its partition rule is not published), discretisations other than ``regular`` on
``<piston_focused>``, ``waveorder`` 2, ``autofit``,
``<saveseriewaves>``, ``<calcserielength>``, AWAS on these paddles, and the second-order
velocities of ``<savemotion>`` (its files hold Time, the motion, Elevation_o1, Elevation_o2
and, with ``zpos``, Velx_o1 and Velz_o1).
Units SI (m, s, rad; Hz for f).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..io.text_files import write_lines
from . import mersenne_twister as mt
from . import wave_focused as wfo
from . import wave_theory as wt
from .wave_paddle import FLAP, PISTON, SaveMotion, is_active, paddle_axes, paddle_header, value

JONSWAP, PIERSON_MOSKOWITZ = "jonswap", "pierson-moskowitz"
_SPECTRUM_NAMES = {JONSWAP: "JONSWAP", PIERSON_MOSKOWITZ: "Pierson-Moskowitz"}
_DISCRETIZATIONS = ("regular", "random", "stretched", "cosstretched")
_SUPPORTED_DISCRETIZATIONS = ("regular", "random", "cosstretched")
_DISCRETIZATION_NAMES = {"regular": "Regular", "random": "Random",
                         "cosstretched": "Cosine Stretched"}
SEED_SKIP = 37          # MT19937 outputs drawn before the phases
RANGE_STEP = 0.005      # Hz, the grid of the frequency range
RANGE_LEVEL = 0.01      # S / S(fp) at the ends of the range
RANGE_TOP = 5.0         # Hz, the highest fmax

_COMMON = {"mkbound", "start", "duration", "depth", "spectrum", "discretization", "waveorder",
           "waveheight", "waveperiod", "gainstroke", "peakcoef", "waves", "randomseed",
           "serieini", "ramptime", "saveserie", "saveseriewaves", "calcserielength",
           "savemotion", "awas_zsurf"}
_SERIES = {"serieini", "saveserie", "saveseriewaves", "calcserielength"}
_ALLOWED = {"piston_spectrum": _COMMON | {"pistondir"},
            "flap_spectrum": _COMMON | {"variabledraft", "flapaxis0", "flapaxis1"},
            "piston_focused": (_COMMON - _SERIES) | {"pistondir"} | wfo.OPTIONS}
_NOT_SUPPORTED = {"saveseriewaves": "the wave heights of the series (<saveseriewaves>)",
                  "calcserielength": "the series length (<calcserielength>)",
                  "awas_zsurf": "active wave absorption on a spectrum paddle (<awas_zsurf>)"}


def spectral_density(f, spectrum: str, hs: float, tp: float, gamma: float):
    """S(f) [m^2 s] of ``spectrum`` (JONSWAP or PIERSON_MOSKOWITZ) at f [Hz]."""
    f = np.asarray(f, np.float64)
    s = hs * hs * tp ** -4 * f ** -5.0 * np.exp(-1.25 * (tp * f) ** -4.0)
    if spectrum == PIERSON_MOSKOWITZ:
        return 5.0 / 16.0 * s
    beta = 0.0624 / (0.230 + 0.0336 * gamma - 0.185 / (1.9 + gamma))
    sigma = np.where(f <= 1.0 / tp, 0.07, 0.09)
    return beta * s * gamma ** np.exp(-(tp * f - 1.0) ** 2 / (2.0 * sigma * sigma))


def frequency_range(density, tp: float) -> tuple:
    """(fmin, fmax) [Hz]: the grid points (RANGE_STEP apart, from 0) at or below the
    frequencies where density(f) = RANGE_LEVEL density(fp), below and above fp = 1 / tp;
    fmax at most RANGE_TOP (fmin >= RANGE_TOP when the spectrum lies above it)."""
    fp = 1.0 / tp
    level = RANGE_LEVEL * float(density(fp))
    grid = np.arange(1, int(math.ceil(20.0 * fp / RANGE_STEP)) + 1) * RANGE_STEP
    above = density(grid) >= level
    first = int(np.argmax(above))
    last = len(grid) - 1 - int(np.argmax(above[::-1]))
    return grid[first - 1] if first > 0 else 0.0, min(grid[last], RANGE_TOP)


def regular_discretization(fmin: float, fmax: float, n: int) -> tuple:
    """(f_i, df_i) [Hz] of n equal bins over [fmin, fmax], f_i at the bin centres."""
    width = (fmax - fmin) / n
    return fmin + (np.arange(n) + 0.5) * width, np.full(n, width)


def cosine_stretched_low_count(fmin: float, fp: float, fmax: float, n: int) -> int:
    """N_low of the ``cosstretched`` discretisation: 1 + floor((n - 1) (fp - fmin) /
    (fmax - fmin)), the number of its n + 1 frequency points at or below fp."""
    return 1 + int(math.floor((n - 1) * (fp - fmin) / (fmax - fmin)))


def cosine_stretched_discretization(fmin: float, fp: float, fmax: float, n: int) -> tuple:
    """(f_i, df_i) [Hz] of the ``cosstretched`` discretisation: n components at the first n
    of n + 1 points clustered at fp = 1 / Tp (needs N_low >= 2, see the module docstring)."""
    n_low = cosine_stretched_low_count(fmin, fp, fmax, n)
    n_high = n + 1 - n_low
    low = fmin + (fp - fmin) * np.sin(0.5 * math.pi * np.arange(n_low) / (n_low - 1))
    cos = np.cos(0.5 * math.pi * np.arange(1, n_high + 1) / n_high)
    high = fp + (fmax - fp) - (fmax - fp) * cos
    f = np.concatenate([low, high])
    width = np.empty(n)
    width[0] = 0.5 * (f[1] - f[0])
    width[1:n - 1] = 0.5 * (f[2:n] - f[:n - 2])
    width[n - 1] = (f[n] - f[n - 1]) + 0.5 * (f[n - 1] - f[n - 2])
    return f[:n], width


def seeded_uniforms(seed: int, start: int, count: int) -> np.ndarray:
    """u_j = o_j / 2^32 for j = start .. start + count - 1, o_j the outputs of MT19937(seed)."""
    return mt.outputs(seed, start + count)[start:].astype(np.float64) / 4294967296.0


def random_discretization(fmin: float, fmax: float, n: int, seed: int) -> tuple:
    """(f_i, df_i) [Hz] of the ``random`` discretisation: bin edges moved from the regular
    ones by (u_j - 1/2) df, u_j = U_(37+n+j-1) for the inner edges j = 1 .. n - 1 and 1/2 at
    fmin and fmax; df_i = df - df u_i + df u_(i+1), f_i at the bin centres."""
    width = (fmax - fmin) / n
    u = np.concatenate([[0.5], seeded_uniforms(seed, SEED_SKIP + n, n - 1), [0.5]])
    inner = fmin + np.arange(1, n) * width + (u[1:-1] - 0.5) * width
    edges = np.concatenate([[fmin], inner, [fmax]])
    return 0.5 * (edges[:-1] + edges[1:]), width - width * u[:-1] + width * u[1:]


def phases(seed: int, n: int) -> np.ndarray:
    """phi_i [rad]: zeros for seed 0, else 2 pi (1 - u_(37+i)) (MT19937(seed) uniforms)."""
    if seed == 0:
        return np.zeros(n)
    return 2.0 * math.pi * (1.0 - seeded_uniforms(seed, SEED_SKIP, n))


def set_down_coefficients(k, omega, depth: float, gravity: float) -> np.ndarray:
    """B-_ij [1/m] of Sharma & Dean 1981 (zero diagonal), k [1/m], omega [rad/s]."""
    r = omega * omega / gravity
    sr = np.sqrt(r)
    ki, kj = k[:, None], k[None, :]
    ri, rj = r[:, None], r[None, :]
    si, sj = sr[:, None], sr[None, :]
    dk = np.abs(ki - kj)
    n = len(k)
    off = ~np.eye(n, dtype=bool)
    num = ((si - sj) * (sj * (ki * ki - ri * ri) - si * (kj * kj - rj * rj))
           + 2.0 * (si - sj) ** 2 * (ki * kj + ri * rj))
    den = (si - sj) ** 2 - dk * np.tanh(dk * depth)
    d = np.zeros((n, n))
    d[off] = num[off] / den[off]
    b = 0.25 * ((d - (ki * kj + ri * rj)) / np.sqrt(ri * rj) + ri + rj)
    return np.where(off, b, 0.0)


@dataclass
class SaveSerie:
    """One ``<saveserie>``: series times tmin..tmax [s] every dt [s] at ``xpos`` [m]."""

    tmin: float
    tmax: float
    dt: float
    xpos: float


@dataclass
class SpectrumPaddle:
    """A piston or flap generating irregular waves (SI units; arrays of shape (N,))."""

    kind: int                    # PISTON or FLAP
    mkbound: int
    mk: int
    start: float                 # s
    duration: float              # s (0: until the end of the run)
    end: float                   # s, end of the theoretical series
    depth: float                 # m
    spectrum: str                # JONSWAP or PIERSON_MOSKOWITZ
    discretization: str          # "regular", "random" or "cosstretched"
    hs: float                    # m, significant height
    tp: float                    # s, peak period
    gamma: float                 # -, JONSWAP peak enhancement
    seed: int
    gain: float                  # -
    serie_start: float           # s, series time at tau = 0 (``serieini``)
    ramp_time: float             # s
    gravity: float               # m/s^2
    fmin: float                  # Hz
    fmax: float                  # Hz
    freq: np.ndarray             # Hz, f_i
    width: np.ndarray            # Hz, df_i
    density: np.ndarray          # m^2 s, S(f_i)
    amp: np.ndarray              # m, a_i
    k: np.ndarray                # 1/m
    phase: np.ndarray            # rad, phi_i
    motion_amp: np.ndarray       # piston: m; flap: rad (gain included)
    direction: np.ndarray        # (3,) unit piston direction
    axis0: np.ndarray            # (3,) m
    axis1: np.ndarray            # (3,) m
    draft: float                 # m, flap hinge height above the bottom
    order: int = 1
    focus: object = None         # Focus of a <piston_focused>, else None
    savemotion: list = field(default_factory=list)
    saveserie: list = field(default_factory=list)
    awas: object = None
    _set_down: np.ndarray = None
    spectral = True              # (not a field) told apart from RegularPaddle by this
    solitary = False

    @property
    def omega(self) -> np.ndarray:
        return 2.0 * math.pi * self.freq

    @property
    def ramp(self) -> float:
        return self.ramp_time

    def local_time(self, t):
        tau = np.asarray(t, np.float64) - self.start
        return np.minimum(tau, self.duration) if self.duration > 0 else tau

    def ramp_factor(self, tau):
        if self.ramp_time <= 0:
            return np.ones_like(tau)
        s = np.clip(tau / self.ramp_time, 0.0, 1.0)
        return s * s * (6.0 - 8.0 * s + 3.0 * s * s)

    def fade_factor(self, tau):
        """The final ramp of a focused paddle: r((fmovtime - tau) / fmovramp), 0 after
        fmovtime (1 without it)."""
        if self.focus is None or self.focus.fade_time <= 0:
            return np.ones_like(tau)
        s = np.clip((self.focus.fade_end - tau) / self.focus.fade_time, 0.0, 1.0)
        return s * s * (6.0 - 8.0 * s + 3.0 * s * s)

    def series_motion(self, s):
        """The motion of the series without ramp at series times ``s`` [s]."""
        th = np.outer(np.atleast_1d(s), self.omega) + self.phase
        return np.sin(th) @ self.motion_amp

    def motion(self, t):
        """X [m] (piston) or angle [rad] (flap) at times ``t`` [s]."""
        tau = np.atleast_1d(self.local_time(t))
        val = (self.ramp_factor(tau) * self.fade_factor(tau)
               * self.series_motion(tau + self.serie_start))
        # from tau = 0 on, as DualSPHysics's series (its particles move from the first step)
        return np.where(tau >= 0, val, 0.0)

    def series_theory(self, s, x, z=None):
        """(eta1, eta2, u1, w1) without ramp at series times ``s`` and (x, z)."""
        if self._set_down is None:
            self._set_down = set_down_coefficients(self.k, self.omega, self.depth,
                                                   self.gravity)
        th = np.outer(np.atleast_1d(s), self.omega) - self.k * x + self.phase
        ca, sa = np.cos(th) * self.amp, np.sin(th) * self.amp
        eta1 = ca.sum(axis=1)
        # sum_{i,j} a_i a_j B_ij cos(th_i - th_j) = C B C^T + S B S^T per row (B symmetric)
        b = self._set_down
        eta2 = eta1 + np.einsum("ti,ij,tj->t", ca, b, ca) + np.einsum("ti,ij,tj->t", sa, b, sa)
        if z is None:
            return eta1, eta2, None, None
        kd = self.k * self.depth
        cu = self.omega * np.cosh(self.k * (z + self.depth)) / np.sinh(kd)
        cw = self.omega * np.sinh(self.k * (z + self.depth)) / np.sinh(kd)
        return eta1, eta2, ca @ cu, -(sa @ cw)

    def theory(self, t, x, z=None):
        """(eta1, eta2, u1, w1) at times ``t`` (ramped; 0 outside [start, end])."""
        t = np.atleast_1d(np.asarray(t, np.float64))
        tau = t - self.start
        out = self.series_theory(tau + self.serie_start, x, z)
        inside = (t >= self.start) & (t <= self.end)
        r = self.ramp_factor(tau)
        return tuple(None if v is None else np.where(inside, r * v, 0.0) for v in out)


def _check_children(node):
    allowed = _ALLOWED[node.tag]
    for c in node.children:
        if c.tag.startswith("_"):
            continue
        if c.tag not in allowed:
            raise InputError(f"<{node.tag}><{c.tag}> is not a known option", line=c.line,
                             valid="options: " + ", ".join(sorted(allowed)))
        if c.tag in _NOT_SUPPORTED and is_active(c):
            raise InputError(f"<{node.tag}><{c.tag}>: {_NOT_SUPPORTED[c.tag]} is not supported",
                             line=c.line, valid="remove it or set active=\"false\"")


def _text(node, tag, default):
    c = node.find(tag)
    return default if c is None or c.get("value") is None else str(c.get("value")).strip().lower()


def _positive(node, tag, what):
    v = value(node, tag, what=what)
    if not v > 0:
        raise InputError(f"<{node.tag}><{tag} value=\"{v:g}\"> must be > 0", line=node.line,
                         valid=what)
    return v


def _spectrum_options(node):
    spectrum = _text(node, "spectrum", None)
    if spectrum not in _SPECTRUM_NAMES:
        raise InputError(f"<{node.tag}><spectrum value=\"{spectrum}\"> is not a spectrum",
                         line=node.line, valid="jonswap or pierson-moskowitz")
    focused = node.tag == "piston_focused"
    disc = _text(node, "discretization", "regular" if focused else "stretched")
    if disc not in _DISCRETIZATIONS:
        raise InputError(f"<{node.tag}><discretization value=\"{disc}\"> is not known",
                         line=node.line, valid="regular, random, stretched or cosstretched "
                         "(stretched, the default, is not supported)")
    if disc not in _SUPPORTED_DISCRETIZATIONS or (focused and disc != "regular"):
        valid = ("regular" if focused else ", ".join(_SUPPORTED_DISCRETIZATIONS[:-1])
                 + " or " + _SUPPORTED_DISCRETIZATIONS[-1])
        raise InputError(f"<{node.tag}><discretization value=\"{disc}\">: the {disc} "
                         "discretisation is not supported"
                         + ("" if focused else " (stretched is the default)"),
                         line=node.line, valid=f"<discretization value=\"{valid}\"/>")
    order = int(value(node, "waveorder", default=1.0))
    if order != 1:
        raise InputError(f"<{node.tag}><waveorder value=\"{order}\">: second-order irregular "
                         "generation is not supported", line=node.line, valid="1")
    ini = node.find("serieini")
    if ini is not None and str(ini.get("autofit", "false")).strip().lower() in ("true", "1"):
        raise InputError(f"<{node.tag}><serieini autofit=\"true\"> is not supported",
                         line=ini.line, valid="autofit=\"false\" and the initial time in value")
    n = int(value(node, "waves", default=128.0 if focused else 50.0))
    if n < 1:
        raise InputError(f"<{node.tag}><waves value=\"{n}\"> must be >= 1", line=node.line,
                         valid="the number of wave components (default 50; focused 128)")
    seed = value(node, "randomseed", what="the seed of the random phases (0: none)")
    if not (0 <= seed < 2 ** 32 and seed == int(seed)):
        raise InputError(f"<{node.tag}><randomseed value=\"{seed:g}\"> is not a seed",
                         line=node.line, valid="an integer in [0, 4294967295] (0: zero phases)")
    return spectrum, disc, n, int(seed)


def _discretize(node, disc, fmin, tp, fmax, n, seed) -> tuple:
    """(f_i, df_i) [Hz] of the ``regular``, ``random`` or ``cosstretched`` discretisation."""
    if disc == "regular":
        return regular_discretization(fmin, fmax, n)
    if disc == "random":
        return random_discretization(fmin, fmax, n, seed)
    if cosine_stretched_low_count(fmin, 1.0 / tp, fmax, n) < 2:
        least = n + 1           # fmin < fp, so the count grows past 2
        while cosine_stretched_low_count(fmin, 1.0 / tp, fmax, least) < 2:
            least += 1
        raise InputError(f"<{node.tag}><waves value=\"{n}\">: the cosstretched "
                         f"discretisation needs two frequencies in [{fmin:g}, {1.0 / tp:g}] Hz "
                         "(DualSPHysics's frequencies are not numbers there)", line=node.line,
                         valid=f"at least {least} waves, or another discretisation")
    return cosine_stretched_discretization(fmin, 1.0 / tp, fmax, n)


def parse_spectrum_paddle(node, mk_of_bound, prm, gravity) -> SpectrumPaddle:
    """The SpectrumPaddle of a ``<piston_spectrum>``, ``<flap_spectrum>`` or
    ``<piston_focused>`` XmlNode."""
    _check_children(node)
    kind = FLAP if node.tag == "flap_spectrum" else PISTON
    mkbound = int(value(node, "mkbound", what="the mkbound of the paddle particles"))
    if mkbound not in mk_of_bound:
        raise InputError(f"<{node.tag}><mkbound value=\"{mkbound}\"> names no moving boundary",
                         line=node.line, valid="the mkbound of a boundary with a <motion> object")
    spectrum, disc, n, seed = _spectrum_options(node)
    depth = _positive(node, "depth", "the water depth in m (> 0)")
    hs = _positive(node, "waveheight", "the significant wave height in m (> 0)")
    tp = _positive(node, "waveperiod", "the peak period in s (> 0)")
    gamma = value(node, "peakcoef", default=3.3)
    draft = value(node, "variabledraft", default=0.0)
    if kind == FLAP and not -depth < draft < depth:
        raise InputError(f"<flap_spectrum><variabledraft value=\"{draft}\"> is outside "
                         "(-depth, depth)", line=node.line,
                         valid=f"a hinge height in ({-depth}, {depth}) m")
    density = lambda f: spectral_density(f, spectrum, hs, tp, gamma)  # noqa: E731
    fmin, fmax = frequency_range(density, tp)
    if fmin >= fmax:
        raise InputError(f"<{node.tag}><waveperiod value=\"{tp:g}\">: the spectrum lies above "
                         f"{RANGE_TOP:g} Hz, where the frequency range ends", line=node.line,
                         valid=f"a peak period whose spectrum starts below {RANGE_TOP:g} Hz "
                         "(Tp above about 0.2 s)")
    freq, width = _discretize(node, disc, fmin, tp, fmax, n, seed)
    dens = density(freq)
    k = np.array([wt.wave_number(1.0 / f, depth, gravity) for f in freq])
    focus = None
    if node.tag == "piston_focused":
        focus = wfo.parse_focus(node, hs, tp, fmax, depth, gravity)
        amp, phase = wfo.focused_components(focus, dens, width, 2.0 * math.pi * freq, k)
    else:
        amp, phase = np.sqrt(2.0 * dens * width), phases(seed, n)
    gain = value(node, "gainstroke", default=1.0)
    if kind == PISTON:
        motion_amp = gain * amp / np.array([wt.piston_height_over_stroke(q * depth) for q in k])
    else:
        m1 = np.array([wt.flap_height_over_stroke(q, depth, draft) for q in k])
        motion_amp = np.arctan(gain * amp / (m1 * (depth - draft)))
    tmax = float(prm["TimeMax"])
    start = value(node, "start", default=0.0)
    duration = value(node, "duration", default=0.0)
    direction, axis0, axis1 = paddle_axes(node, kind)
    paddle = SpectrumPaddle(
        kind=kind, mkbound=mkbound, mk=mk_of_bound[mkbound], start=start, duration=duration,
        end=min(start + duration, tmax) if duration > 0 else tmax, depth=depth,
        spectrum=spectrum, discretization=disc, hs=hs, tp=tp, gamma=gamma, seed=seed,
        gain=gain,
        serie_start=value(node, "serieini", default=0.0),
        ramp_time=value(node, "ramptime", default=0.0), gravity=gravity, fmin=fmin, fmax=fmax,
        freq=freq, width=width, density=dens, amp=amp, k=k, phase=phase,
        motion_amp=motion_amp, direction=direction, axis0=axis0, axis1=axis1, draft=draft,
        focus=focus)
    for sm in node.findall("savemotion"):
        z = sm.get("zpos")
        paddle.savemotion.append(SaveMotion(
            duration=float(sm.get("time", tmax)), dt=float(sm.get("timedt", prm["TimeOut"])),
            xpos=float(sm.get("xpos", 0.0)), zpos=None if z is None else float(z)))
    if not paddle.savemotion:       # DualSPHysics writes one for every spectrum paddle
        paddle.savemotion.append(SaveMotion(duration=tmax, dt=float(prm["TimeOut"]),
                                            xpos=0.0, zpos=None))
    for ss in node.findall("saveserie"):
        paddle.saveserie.append(SaveSerie(
            tmin=float(ss.get("timemin", 0.0)), tmax=float(ss.get("timemax", tmax)),
            dt=float(ss.get("timedt", prm["TimeOut"])), xpos=float(ss.get("xpos", 0.0))))
    return paddle


# ------------------------------------------------------------------- output files
def _spectrum_lines(p: SpectrumPaddle) -> list:
    return [f"Spectrum: {_SPECTRUM_NAMES[p.spectrum]}",
            f"Discretization: {_DISCRETIZATION_NAMES[p.discretization]}",
            f"Number of basic waves: {len(p.freq)}"]


def describe(p: SpectrumPaddle) -> list:
    """The description lines DualSPHysics writes for a spectrum paddle (Run.out and the
    savemotion files; its 'Execution mode' line is left out)."""
    g = lambda v: f"{v:g}"  # noqa: E731
    what = "Focused" if p.focus is not None else "Spectrum"
    lines = paddle_header(p, what) + [
        f"Depth: {g(p.depth)} [m]" + ("" if p.kind == PISTON else
                                      f"  (VariableDraft: {g(p.draft)} [m])"),
        f"InitialRamp: {g(p.ramp_time)} [s]"]
    lines += _spectrum_lines(p)
    lines += ["Wave order generation: 1st", f"WaveHeight-significant: {g(p.hs)} [m]",
              f"WavePeriod-peak: {g(p.tp)} [s]", f"GainStroke: {g(p.gain)}",
              "Peak coefficient: " + (g(p.gamma) if p.spectrum == JONSWAP else "NONE"),
              f"Random seed: {p.seed}"]
    if p.focus is not None:
        return lines + wfo.describe(p.focus)
    return lines + [f"Serie initial time: {g(p.serie_start)} [s]", "Minimum Serie length: ?"]


def write_savemotion(outdir, p: SpectrumPaddle, path_of) -> list:
    """The ``<savemotion>`` files (``path_of(p, index)`` names them); returns their paths."""
    paths = []
    for i, sm in enumerate(p.savemotion):
        n = int(math.floor(sm.duration / sm.dt + 1e-9)) + 1
        t = p.start + np.arange(n) * sm.dt
        eta1, eta2, u1, w1 = p.theory(t, sm.xpos, sm.zpos)
        cols = [t, p.motion(t), eta1, eta2]
        head = ["Time [s]", "Position [m]" if p.kind == PISTON else "Angle [deg]",
                "Elevation_o1 [m]", "Elevation_o2 [m]"]
        if sm.zpos is not None:
            cols += [u1, w1]
            head += ["Velx_o1 [m/s]", "Velz_o1 [m/s]"]
        where = f"xpos:{sm.xpos:g} [m]" + ("" if sm.zpos is None else f"  zpos:{sm.zpos:g} [m]")
        lines = describe(p) + [f"SaveMotion: [time:{sm.duration:g} [s]  dt:{sm.dt:g} [s]  "
                               f"{where}]", "", ";".join(head)]
        data = np.column_stack(cols)
        if p.start > 0:
            lines.append(";".join(["0"] * data.shape[1]))
        lines += [";".join(f"{v:f}" for v in row) for row in data]
        path = path_of(p, i)
        write_lines(os.path.join(outdir, path), lines)
        paths.append(os.path.join(outdir, path))
    return paths


def bar_edges(p: SpectrumPaddle) -> tuple:
    """The left and right ends [Hz] of the bars of ``_Energy.csv`` as DualSPHysics computes
    them: fmin + the running sum of the widths (right = left + df_i); for ``random``,
    f_i - df_i / 2 (fmin for the first) and the next bar's left end (fmax for the last)."""
    if p.discretization == "random":
        left = np.concatenate([[p.fmin], p.freq[1:] - p.width[1:] / 2])
        return left, np.append(left[1:], p.fmax)
    left = p.fmin + np.concatenate([[0.0], np.cumsum(p.width)[:-1]])
    return left, left + p.width


def write_energy(outdir, p: SpectrumPaddle) -> str:
    """``WavePaddle_mkb%04d_Energy.csv``: the discretised spectrum and its bars."""
    g = lambda v: f"{v:g}"  # noqa: E731
    e = lambda v: f"{v:20.12E}"  # noqa: E731
    lines = _spectrum_lines(p) + [
        f"WaveHeight-significant: {g(p.hs)} [m]", f"WavePeriod-peak: {g(p.tp)} [s]",
        "Peak coefficient: " + (g(p.gamma) if p.spectrum == JONSWAP else "NONE"),
        f"Random seed: {p.seed if p.discretization == 'random' else 0}",
        f"Frequency range: {g(p.fmin)} - {g(p.fmax)} [Hz]", "",
        "Frequency [Hz];Energy [m^2*s];Af;;;BarFreq;BarEnergy"]
    left, right = bar_edges(p)
    bars = []
    for fl, fr, s in zip(left, right, p.density):
        bars += [(fl, None), (fl, s), (fr, s)]
    bars.append((p.fmax, None))
    for i, (bf, be) in enumerate(bars):
        row = (f"{e(p.freq[i])};{e(p.density[i])};{e(p.width[i])};;;" if i < len(p.freq)
               else ";;;;;")
        lines.append(row + f"{e(bf)};" + ("0" if be is None else e(be)))
    path = os.path.join(outdir, f"WavePaddle_mkb{p.mkbound:04d}_Energy.csv")
    write_lines(path, lines)
    return path


def _serie_times(ss: SaveSerie) -> np.ndarray:
    """DualSPHysics's series times: t += dt from tmin, each written, until one past tmax."""
    times, t = [], ss.tmin
    while True:
        times.append(t)
        if t > ss.tmax:
            return np.array(times)
        t += ss.dt


def write_series(outdir, p: SpectrumPaddle) -> list:
    """The ``<saveserie>`` files ``WavePaddle_mkb%04d_Serie.csv`` (series time, no ramp;
    the flap angle in radians, labelled [deg] as DualSPHysics does)."""
    paths = []
    g = lambda v: f"{v:g}"  # noqa: E731
    for i, ss in enumerate(p.saveserie):
        s = _serie_times(ss)
        eta1, eta2, _, _ = p.series_theory(s, ss.xpos)
        motion = p.series_motion(s)
        lines = [describe(p)[0]] + _spectrum_lines(p) + [
            "Wave order generation: 1st", f"WaveHeight-significant: {g(p.hs)} [m]",
            f"WavePeriod-peak: {g(p.tp)} [s]", f"GainStroke: {g(p.gain)}",
            "Peak coefficient: " + (g(p.gamma) if p.spectrum == JONSWAP else "NONE"),
            f"Random seed: {p.seed}", f"Frequency range: {g(p.fmin)} - {g(p.fmax)} [Hz]",
            f"Gravity: {g(p.gravity)} [m/s^2]", describe(p)[4],
            f"SaveSerie: [tmin:{g(ss.tmin)} [s]  tmax:{g(ss.tmax)} [s]  dt:{g(ss.dt)} [s]  "
            f"xpos:{g(ss.xpos)} [m]]", "",
            "Time [s];elevation_o1 [m];elevation_o2 [m];"
            + ("pistonpos [m]" if p.kind == PISTON else "flapangle [deg]")]
        lines += [f"{a:f};{b:20.12E};{c:20.12E};{d:20.12E}"
                  for a, b, c, d in zip(s, eta1, eta2, motion)]
        suffix = "" if i == 0 else f"_{i:02d}"
        path = os.path.join(outdir, f"WavePaddle_mkb{p.mkbound:04d}_Serie{suffix}.csv")
        write_lines(path, lines)
        paths.append(path)
    return paths

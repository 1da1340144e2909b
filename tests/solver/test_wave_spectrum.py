"""Irregular-wave paddles (physics/wave_spectrum.py): the spectrum, its discretisation, the
paddle series and the savemotion files equal DualSPHysics 5.4's for the zero-phase seed and
for seed 3 (tests/data/dualsphysics/wave_spectrum, see SOURCE.md there); the paddle motion
carries the target Hm0 and Tp;
the paddle particles follow the series in a run and a restart continues it bitwise;
unsupported options stop with exit 2 naming them."""

import math
import os

import numpy as np
import pytest

from gencase.cli import main as gencase_main
from gencase.xmlread import parse_file, parse_string
from sphsolver.errors import InputError
from sphsolver.io import XmlNode, list_parts, read_case, read_part
from sphsolver.physics import wave_paddle as wpad
from sphsolver.physics import wave_spectrum as wsp
from sphsolver.physics import wave_theory as wt
from sphsolver.run import run_case

from test_wave_paddle import fake_case, read_dsph

DATA = os.path.join(os.path.dirname(__file__), "..", "data", "dualsphysics", "wave_spectrum")
PRM = {"TimeMax": 30.0, "TimeOut": 0.1}


@pytest.fixture(scope="module")
def paddles():
    root = parse_file(os.path.join(DATA, "Spectrum2D_Def.xml"))
    node = root.find("execution").find("special").find("wavepaddles")
    return wpad.parse_wavepaddles(node, fake_case(range(1, 6)), PRM)


def read_serie(path):
    lines = open(path).read().splitlines()
    i = next(k for k, line in enumerate(lines) if line.startswith("Time [s]"))
    return lines[:i + 1], np.array([[float(v) for v in line.split(";")] for line in lines[i + 1:]])


def assert_serie_as_dualsphysics(path, data):
    """Our _Serie.csv ``path`` has DualSPHysics's header and values to 1e-12 m (the file of
    the same name in ``data``)."""
    name = os.path.basename(path)
    head_ref, ref = read_serie(os.path.join(data, name))
    head, ours = read_serie(path)
    assert head == head_ref, name
    assert ours.shape == ref.shape, name
    assert np.max(np.abs(ours - ref)) < 1e-12, name


def assert_savemotion_as_dualsphysics(path, data):
    """Our savemotion file ``path`` has DualSPHysics's header (but its execution mode),
    columns (but Velx_o2, Velz_o2, which are not written), rows, and values to the 6 printed
    decimals (the file of the same name in ``data``); returns (columns, DualSPHysics's
    table)."""
    name = os.path.basename(path)
    head_ref, cols_ref, ref = read_dsph(os.path.join(data, name))
    head, cols, ours = read_dsph(path)
    assert [h for h in head_ref if not h.startswith("Execution mode")] == head, name
    assert cols == cols_ref[:len(cols)], name
    assert ours.shape == (ref.shape[0], len(cols)), name
    assert np.max(np.abs(ours - ref[:, :len(cols)])) <= 1.0000001e-6, name
    return cols, ref


def test_spectrum_and_discretisation_equal_dualsphysics(paddles, tmp_path):
    """The _Energy.csv files (frequency range, S(f_i), df, bars: 13 digits) are identical."""
    assert [p.mkbound for p in paddles] == [1, 2, 3]
    for p in paddles:
        ours = wsp.write_energy(tmp_path, p)
        name = os.path.basename(ours)
        assert open(ours).read() == open(os.path.join(DATA, name)).read(), name
    p = paddles[0]
    s_peak = wsp.spectral_density(1 / p.tp, p.spectrum, p.hs, p.tp, p.gamma)
    for f in (p.fmin + wsp.RANGE_STEP, p.fmax):
        assert wsp.spectral_density(f, p.spectrum, p.hs, p.tp, p.gamma) >= 0.01 * s_peak
    for f in (p.fmin, p.fmax + wsp.RANGE_STEP):
        assert wsp.spectral_density(f, p.spectrum, p.hs, p.tp, p.gamma) < 0.01 * s_peak


def test_zero_phase_series_equal_dualsphysics(paddles, tmp_path):
    """Seed 0: the _Serie.csv elevations (1st and 2nd order) and paddle series to 1e-12 m
    (13 printed digits), the savemotion columns to their 6 printed decimals."""
    for p in paddles[:2]:
        (path,) = wsp.write_series(tmp_path, p)
        assert_serie_as_dualsphysics(path, DATA)
        (path,) = wsp.write_savemotion(tmp_path, p, wpad.savemotion_name)
        name = os.path.basename(path)
        cols, ref = assert_savemotion_as_dualsphysics(path, DATA)
        t = ref[1:, 0]
        sm = p.savemotion[0]
        exact = [p.motion(t), *p.theory(t, sm.xpos, sm.zpos)]
        for k in range(1, len(cols)):
            assert np.max(np.abs(exact[k - 1] - ref[1:, k])) <= 5.0001e-7, (name, cols[k])


def test_seeded_series_has_the_target_spectrum(paddles, tmp_path):
    """Seed 3 (mkbound 3): DualSPHysics's 200 s _Serie.csv (elevation and piston series) to
    1e-12 m and its savemotion file to the 6 printed decimals (its phases 2 pi (1 - u) from
    MT19937(3)); the elevation implied by our paddle motion (piston stroke spectrum times H/S
    per frequency) has Hm0 and Tp within 5 % of the target."""
    p = paddles[2]
    _, ref = read_serie(os.path.join(DATA, "WavePaddle_mkb0003_Serie.csv"))
    (path,) = wsp.write_series(tmp_path, p)
    _, ours = read_serie(path)
    assert ours.shape == ref.shape
    assert np.max(np.abs(ours - ref)) < 1e-12
    (path,) = wsp.write_savemotion(tmp_path, p, wpad.savemotion_name)
    _, cols, ref = read_dsph(os.path.join(DATA, "WavePaddle_mkb0003.csv"))
    _, _, ours = read_dsph(path)
    assert ours.shape == ref.shape
    assert np.max(np.abs(ours - ref)) <= 1.0000001e-6
    dt = 0.05
    t = np.arange(int(2000 / dt)) * dt
    x = p.motion(t)
    spec = np.abs(np.fft.rfft(x)) ** 2 * 2 * dt / len(x)
    f = np.fft.rfftfreq(len(x), dt)
    band = (f > 0) & (f < 2 * p.fmax)   # beyond: only the leakage of a non-periodic record
    assert np.sum(spec[~band][1:]) < 1e-3 * np.sum(spec[band])
    kd = np.array([wt.wave_number(1 / q, p.depth, p.gravity) * p.depth for q in f[band]])
    elev = spec[band] * np.array([wt.piston_height_over_stroke(q) for q in kd]) ** 2
    hm0 = 4 * math.sqrt(np.sum(elev) * (f[1] - f[0]))
    tp = 1 / f[band][int(np.argmax(elev))]
    assert hm0 == pytest.approx(p.hs, rel=0.05)
    assert tp == pytest.approx(p.tp, rel=0.05)
    # a different seed gives other phases, the same amplitudes
    assert not np.allclose(wsp.phases(3, 30), wsp.phases(4, 30))
    assert np.array_equal(wsp.phases(0, 5), np.zeros(5))


def test_paddle_particles_move_as_in_dualsphysics(paddles):
    """The zero-phase piston and flap particles of DualSPHysics's run at t = 0.4 s (float32
    positions) are where the paddle series puts them."""
    path = os.path.join(DATA, "paddle_particles.csv")
    t = float(open(path).readline().split("t = ")[-1].split(" s")[0])
    d = np.loadtxt(path, delimiter=";", skiprows=2)
    ranges = {1: (1124, 1213), 2: (1214, 1303)}
    for p in paddles[:2]:
        lo, hi = ranges[p.mkbound]
        sel = (d[:, 0] >= lo) & (d[:, 0] <= hi)
        x0 = np.column_stack([d[sel, 1], np.zeros(sel.sum()), d[sel, 2]])
        a = float(p.motion(t)[0])
        if p.kind == wpad.PISTON:
            x = x0 + p.direction * a
        else:
            r = x0 - p.axis0
            x = p.axis0 + np.column_stack([r[:, 0] * math.cos(a) + r[:, 2] * math.sin(a),
                                           r[:, 1], -r[:, 0] * math.sin(a) + r[:, 2] * math.cos(a)])
        assert np.max(np.abs(d[sel][:, 3:5] - d[sel][:, 1:3])) > 1e-4, p.mkbound
        assert np.max(np.abs(x[:, [0, 2]] - d[sel][:, 3:5])) < 4e-7, p.mkbound


SPECTRUM_PADDLES = """<wavepaddles>
        <piston_focused>
          <mkbound value="1" /><depth value="0.2" /><spectrum value="jonswap" />
          <waveheight value="0.03" /><waveperiod value="0.8" /><waves value="12" />
          <randomseed value="0" /><xf value="0.1" /><fpretime value="0" /><ramptime value="0.02" />
          <fmovtime value="0.12" /><fmovramp value="0.04" />
        </piston_focused>
        <flap_spectrum>
          <mkbound value="2" /><depth value="0.2" /><spectrum value="pierson-moskowitz" />
          <discretization value="regular" /><waveheight value="0.02" /><waveperiod value="0.6" />
          <flapaxis0 x="1.2" y="0" z="0" /><flapaxis1 x="1.2" y="1" z="0" /><waves value="8" />
          <randomseed value="2" /><start value="0.03" />
        </flap_spectrum>
      </wavepaddles>"""


def tank_xml(paddles):
    """The small tank of test_wave_tank.py with ``paddles`` (a <wavepaddles> block moving
    mkbound 1, a piston at x = 0, and 2, a flap at x = 1.2) instead of its regular paddles,
    and no gauges."""
    from test_wave_tank import TANK as xml
    a, b = xml.index("<wavepaddles>"), xml.index("</gauges>") + len("</gauges>")
    return xml[:a] + paddles + xml[b:]


def run_tank(root, paddles):
    """gencase and a --stable run of tank_xml(paddles) in ``root``; (case, parsed paddles)."""
    xml = root / "Tank_Def.xml"
    xml.write_text(tank_xml(paddles))
    assert gencase_main([str(xml), str(root / "run"), "--quiet"]) == 0
    case = read_case(root / "run" / "Tank.h5")
    code, _ = run_case(root / "run", case, "cpu", {}, stable=True, quiet=True)
    assert code == 0
    node = parse_string(paddles)
    return case, wpad.parse_wavepaddles(node, case, {"TimeMax": 0.16, "TimeOut": 0.04})


def restart_is_bitwise(root, case):
    """A restart from the second part ends where the full run ended, bit for bit."""
    parts = list_parts(root / "run" / "data")
    out = root / "restart"
    code, _ = run_case(out, case, "cpu", {}, stable=True, quiet=True, restart=parts[2])
    assert code == 0
    a, _ = read_part(parts[-1])
    b, _ = read_part(list_parts(out / "data")[-1])
    for key in ("pos", "vel", "rho", "idp"):
        assert np.array_equal(a[key], b[key]), key


@pytest.fixture(scope="module")
def tank(tmp_path_factory):
    root = tmp_path_factory.mktemp("spectrum_tank")
    return (root, *run_tank(root, SPECTRUM_PADDLES))


def test_run_moves_the_particles_with_the_series(tank):
    """In every part of a run the focused piston (its final ramp included: at rest after
    fmovtime) and the seeded Pierson-Moskowitz flap are where their series put them, with
    the series' velocity."""
    root, case, (piston, flap) = tank
    p0, mk0 = case.particles["pos"], case.particles["mk"]
    assert os.path.exists(root / "run" / "WavePaddle_mkb0001_Energy.csv")
    parts = list_parts(root / "run" / "data")
    for path in parts[1:]:
        arr, att = read_part(path)
        t = att["time"]
        order = np.argsort(arr["idp"])
        pos, vel, mk = arr["pos"][order], arr["vel"][order], arr["mk"][order]
        sel = mk == piston.mk
        x = p0[mk0 == piston.mk] + piston.direction * piston.motion(t)[0]
        assert np.max(np.abs(pos[sel] - x)) < 1e-12
        h = 1e-6
        v = (piston.motion(t + h) - piston.motion(t - h))[0] / (2 * h)
        assert np.allclose(vel[sel][:, 0], v, rtol=1e-5, atol=1e-7)
        sel = mk == flap.mk
        a = flap.motion(t)[0]
        r = p0[mk0 == flap.mk] - flap.axis0
        xr = flap.axis0 + np.stack([r[:, 0] * math.cos(a) + r[:, 2] * math.sin(a), r[:, 1],
                                    -r[:, 0] * math.sin(a) + r[:, 2] * math.cos(a)], axis=1)
        assert np.max(np.abs(pos[sel] - xr)) < 1e-12
        assert abs(a) > 0
        moving = t < piston.start + piston.focus.fade_end
        assert (abs(piston.motion(t)[0]) > 1e-4) == moving


def test_restart_continues_bitwise(tank):
    root, case, _ = tank
    restart_is_bitwise(root, case)


def _spectrum_node(extra, spectrum="jonswap"):
    base = [XmlNode("mkbound", {"value": "1"}), XmlNode("depth", {"value": "0.3"}),
            XmlNode("spectrum", {"value": spectrum}), XmlNode("waveheight", {"value": "0.05"}),
            XmlNode("waveperiod", {"value": "1"}), XmlNode("randomseed", {"value": "1"})]
    return XmlNode("wavepaddles", children=[XmlNode("piston_spectrum", children=base + extra,
                                                    line=7)])


_REGULAR = XmlNode("discretization", {"value": "regular"})


@pytest.mark.parametrize("extra,word", [
    ([], "stretched"),
    ([XmlNode("discretization", {"value": "stretched"})], "regular, random or cosstretched"),
    ([_REGULAR, XmlNode("waveorder", {"value": "2"})], "waveorder"),
    ([_REGULAR, XmlNode("serieini", {"value": "0", "autofit": "true"})], "autofit"),
    ([_REGULAR, XmlNode("saveseriewaves", {"timemax": "10"}, line=9)], "saveseriewaves"),
    ([_REGULAR, XmlNode("awas_zsurf", {}, line=9)], "awas_zsurf"),
    ([_REGULAR, XmlNode("waveheigth", {"value": "1"}, line=9)], "waveheigth"),
])
def test_unsupported_options_name_the_option(extra, word):
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(_spectrum_node(extra), fake_case([1]), PRM)
    assert word in str(exc.value)


def test_randomseed_is_required():
    node = _spectrum_node([_REGULAR])
    node.children[0].children = [c for c in node.children[0].children if c.tag != "randomseed"]
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    assert "randomseed" in str(exc.value)
    node.children[0].children.append(XmlNode("randomseed", {"value": "0"}))
    (p,) = wpad.parse_wavepaddles(node, fake_case([1]), PRM)
    assert p.seed == 0 and not p.phase.any()


def test_unknown_spectrum_is_refused():
    with pytest.raises(InputError) as exc:
        wpad.parse_wavepaddles(_spectrum_node([_REGULAR], "tma"), fake_case([1]), PRM)
    assert "<spectrum value=\"tma\">" in str(exc.value)
    assert "pierson-moskowitz" in str(exc.value)

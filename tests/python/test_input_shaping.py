"""The input-shaping baselines against independent computations.

* The swing modes against the sympy linearisation of tests/python/symbolic_model.py (trolley
  held: the "clamped" frequencies) and, with air damping, a numpy eigen-decomposition of the
  damped swing built from the same sympy matrices. Tolerance 1e-9 relative.
* The impulse times and amplitudes re-computed here from the textbook formulas (ZV, ZVD; the
  EI of docs/input_shaping.md) and convolved with numpy: 1e-12.
* The residual vibration re-computed here: 0 for ZV/ZVD at the design frequency (1e-12), the
  tolerance V for EI at it and below V over the band docs/input_shaping.md states.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
import symbolic_model as sm
from antisway import CraneParams, ShapedAsmcTde, ShapedPd, ShapedPdConfig, ShaperConfig

V = 0.05


def _modes_numpy(p: CraneParams, axis: int) -> np.ndarray:
    """(omega, zeta) of the damped swing from the sympy M0 and K (trolley held), slow first."""
    M0, K = sm.linearisation()
    sub = {sym: getattr(p, n) for sym, n in zip(sm.PARAMS, sm.PARAM_NAMES)}
    M = np.array(M0.subs(sub).tolist(), dtype=float)
    Kn = np.array(K.subs(sub).tolist(), dtype=float)
    idx = [2, 4] if axis == 0 else [3, 5]  # th1, th3 (x) or th2, th4 (y)
    ix = np.ix_(idx, idx)
    D = np.diag([p.d_1, p.d_3] if axis == 0 else [p.d_2, p.d_4])
    Minv = np.linalg.inv(M[ix])
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Minv @ Kn[ix], -Minv @ D]])
    lam = np.linalg.eigvals(A)
    lam = lam[lam.imag > 0]
    out = np.array([[abs(z), -z.real / abs(z)] for z in lam])
    return out[np.argsort(out[:, 0])]


def _mode_shaper(kind: str, omega: float, zeta: float):
    wd = omega * math.sqrt(1 - zeta**2)
    K = math.exp(-zeta * math.pi / math.sqrt(1 - zeta**2))
    if kind == "zv":
        a = np.array([1.0, K])
    elif kind == "zvd":
        a = np.array([1.0, 2 * K, K * K])
    else:
        e = (K * K + V * K) / (4 * K * K - V * (1 - K) ** 2)
        a = np.array([e, (1 - 2 * e) * K, e * K * K])
    return np.arange(len(a)) * math.pi / wd, a / a.sum()


def _convolve(s1, s2):
    t = np.add.outer(s1[0], s2[0]).ravel()
    a = np.multiply.outer(s1[1], s2[1]).ravel()
    order = np.argsort(t, kind="stable")
    return t[order], a[order]


def _residual(t, a, omega, zeta):
    wd = omega * math.sqrt(1 - zeta**2)
    w = a * np.exp(zeta * omega * (t - t[-1]))
    return float(abs(np.sum(w * np.exp(1j * wd * t))))


@pytest.fixture(scope="module")
def sympy_clamped():
    return sm.linearised_frequencies()["clamped"]


def test_swing_modes_match_the_sympy_linearisation(sympy_clamped):
    undamped = CraneParams(d_1=0.0, d_2=0.0, d_3=0.0, d_4=0.0)
    m = antisway.swing_modes(undamped)
    for axis in range(2):
        np.testing.assert_allclose(m[axis, :, 0], np.unique(np.round(sympy_clamped, 12)), rtol=1e-9)
        np.testing.assert_allclose(m[axis, :, 1], 0.0, atol=1e-12)
    p = CraneParams(d_1=0.05, d_2=0.2, d_3=0.01, d_4=0.3, l1=1.2, m2=6.0)
    m = antisway.swing_modes(p)
    for axis in range(2):
        np.testing.assert_allclose(m[axis], _modes_numpy(p, axis), rtol=1e-9)


@pytest.mark.parametrize("kind", ["zv", "zvd", "ei"])
def test_impulses_recomputed_in_python(kind):
    c = ShapedPd(ShapedPdConfig(shaper=ShaperConfig(kind=kind)))
    for axis, key in enumerate("xy"):
        modes = _modes_numpy(CraneParams(), axis)
        t, a = _convolve(_mode_shaper(kind, *modes[0]), _mode_shaper(kind, *modes[1]))
        ct, ca = c.impulses[key]
        np.testing.assert_allclose(ct, t, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(ca, a, rtol=1e-12, atol=1e-12)
        assert abs(ca.sum() - 1.0) < 1e-14
        assert c.delay == pytest.approx(max(c.impulses["x"][0][-1], c.impulses["y"][0][-1]))
        for w, z in modes:
            r = _residual(ct, ca, w, z)
            assert antisway.residual_vibration(ct, ca, w, z) == pytest.approx(r, abs=1e-14)
            if kind == "ei":
                assert r < V  # the product of V (own mode) and the other mode's factor
            else:
                assert r < 1e-12


def test_ei_band_is_what_the_docs_state():
    # One mode: residual exactly V at the design frequency, <= V from -20 % to +20 %, and zero
    # at two frequencies inside that band.
    w, z = _modes_numpy(CraneParams(), 0)[0]
    t, a = _mode_shaper("ei", w, z)
    assert antisway.residual_vibration(t, a, w, z) == pytest.approx(V, abs=1e-12)
    ratios = np.linspace(0.8, 1.2, 401)
    res = np.array([_residual(t, a, w * f, z) for f in ratios])
    assert res.max() <= V + 1e-3
    assert res.min() < 1e-3
    zv = _mode_shaper("zv", w, z)
    zvd = _mode_shaper("zvd", w, z)
    # At -20 % frequency (a 1.56 x longer cable for the slow mode) the ordering is the known one.
    assert _residual(*zv, 0.8 * w, z) > _residual(*zvd, 0.8 * w, z) > _residual(t, a, 0.8 * w, z)


def test_shaped_asmc_tde_uses_the_same_shaper():
    a = ShapedAsmcTde(shaper=ShaperConfig(kind="ei"))
    b = ShapedPd(ShapedPdConfig(shaper=ShaperConfig(kind="ei")))
    for k in "xy":
        np.testing.assert_array_equal(a.impulses[k][0], b.impulses[k][0])
    assert a.name == "ei_asmc_tde" and b.name == "ei_pd"


def test_bad_shaper_configuration_names_the_field():
    with pytest.raises(antisway.ConfigError) as e:
        ShaperConfig(ei_tolerance=0.9)
    assert e.value.owner == "ShaperConfig" and e.value.field == "ei_tolerance" and "0.5" in e.value.rule
    with pytest.raises(antisway.ConfigError) as e:
        ShaperConfig(kind="zvdd")
    assert "'zv', 'zvd', 'ei'" in str(e.value)
    with pytest.raises(antisway.ConfigError) as e:
        ShapedPdConfig(Kd=[1.0, -2.0])
    assert e.value.field == "Kd[1]"


@pytest.mark.parametrize("name", antisway.controllers.SHAPED_CONTROLLERS)
def test_every_shaped_controller_brings_scenario1_home(name):
    r = antisway.simulate("scenario1", name)
    assert r.success
    assert r.controller.name == name
    m = r.metrics()
    if name.endswith("_pd"):
        # The shaped reference arrives one shaper delay after the raw one, and the loop follows.
        assert max(m.residual_tracking_error_m) < 1e-3
        assert np.all(np.abs(r.q[-1, :2] - r.scenario.goal) < 1e-3)
    else:
        # ASMC-TDE drives e = q_a - q_r - q_lu to zero, so its trolley follows the swing
        # (docs/reproduction.md): shaped or not, the same residual tracking error.
        ref = antisway.simulate("scenario1", "asmc_tde").metrics()
        np.testing.assert_allclose(m.residual_tracking_error_m, ref.residual_tracking_error_m, rtol=0.2)


def test_shaped_pd_config_comes_from_the_scenario_gains():
    sc = antisway.scenario1().replace(gains={"shaped_pd": {"Kp": [900.0, 1500.0], "limit": {"max_force": [80.0, 80.0]}}})
    c = antisway.make_controller("ei_pd", sc)
    assert list(c.config.Kp) == [900.0, 1500.0]
    assert list(c.config.limit.max_force) == [80.0, 80.0]
    assert c.config.shaper.kind == "ei"
    assert c.config.T == sc.T and c.config.nominal == sc.nominal
    assert "zvd_pd" in antisway.DEFAULT_CONTROLLERS


def test_each_shaping_table_row_is_its_runs_metrics_at_the_larger_axis():
    """A row of the shaping study (docs/input_shaping.md's table) is the run of its scenario with
    the true hook cable off the nominal by the row's error, and its controller: the peak, rms force and chattering of the larger axis, the
    tracking errors of the larger axis and the residual payload swing, as its metrics give."""
    from antisway.experiments.shaping import shaping_table

    rows = shaping_table(controllers=["zvd_pd"], errors=[0.0])
    assert [(r.scenario, r.cable_error, r.controller) for r in rows] == [("scenario1", 0.0, "zvd_pd"),
                                                                           ("scenario2", 0.0, "zvd_pd")]
    for r, sc in zip(rows, (antisway.scenario1(), antisway.scenario2())):
        sc = sc.replace(plant=sc.plant.replace(l1=sc.nominal.l1))  # error 0: the true cable the nominal 1 m
        m = antisway.simulate(sc, "zvd_pd").metrics()
        assert (r.force_peak_N, r.force_rms_N, r.chattering_N_per_s) == (
            max(m.force_peak_N), max(m.force_rms_N), max(m.chattering_N_per_s))
        assert (r.max_tracking_error_m, r.residual_tracking_error_m, r.residual_payload_swing_rad) == (
            max(m.max_tracking_error_m), max(m.residual_tracking_error_m), m.residual_payload_swing_rad)

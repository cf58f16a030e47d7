"""Controller selection (antisway.controllers): the names, the alias, the gains family of each name,
and that make_controller builds the named law with the scenario's own gains, period and nominal
plant; the bound controllers' faults (a time stamp far ahead, a wild reference sample), their
copies and pickles, and their refusal of a second thread while a run holds them."""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest
from _helpers import ran_controller, reference_sample

import antisway
from antisway import _core
from antisway import _core as core
from antisway.controllers import (CONTROLLER_NAMES, DEFAULT_CONTROLLERS, SMC_SAC_ALIAS, family_of, make_controller,
                                  resolve)


def test_names_and_alias():
    assert CONTROLLER_NAMES == ("asmc_tde", "smc_sac", "smc_sac_model", "smc_sac_plain", "tde_lqr", "pd", "zv_pd",
                                "zvd_pd", "ei_pd", "zv_asmc_tde", "zvd_asmc_tde", "ei_asmc_tde", "sway_filter")
    # zvd_pd, the industrial baseline, joined the default set by measurement (docs/input_shaping.md)
    assert DEFAULT_CONTROLLERS == ("asmc_tde", "smc_sac_model", "smc_sac_plain", "tde_lqr", "zvd_pd")
    # decided by measurement (docs/reproduction.md, "Which SMC-SAC")
    assert SMC_SAC_ALIAS == "smc_sac_plain"
    assert resolve("smc_sac") == "smc_sac_plain"
    for name in DEFAULT_CONTROLLERS:
        assert resolve(name) == name


@pytest.mark.parametrize("name, family", [("asmc_tde", "asmc_tde"), ("smc_sac", "smc_sac"),
                                          ("smc_sac_model", "smc_sac"), ("smc_sac_plain", "smc_sac"),
                                          ("tde_lqr", "tde_lqr")])
def test_family_of(name, family):
    assert family_of(name) == family


@pytest.mark.parametrize("bad", ["", "smc", "ASMC_TDE", "smc_sac_", "lqr"])
def test_unknown_names_are_refused_with_the_known_ones(bad):
    for f in (resolve, family_of):
        with pytest.raises(ValueError) as info:
            f(bad)
        assert str(info.value) == (f"unknown controller {bad!r} (known: asmc_tde, smc_sac, smc_sac_model, "
                                   "smc_sac_plain, tde_lqr, pd, zv_pd, zvd_pd, ei_pd, zv_asmc_tde, zvd_asmc_tde, "
                                   "ei_asmc_tde, sway_filter)")
    with pytest.raises(ValueError, match="unknown controller"):
        make_controller(bad, antisway.scenario1())


@pytest.mark.parametrize("name, cls, reading", [("asmc_tde", _core.AsmcTde, None), ("tde_lqr", _core.TdeLqr, None),
                                                ("smc_sac_model", _core.SmcSac, "model"),
                                                ("smc_sac_plain", _core.SmcSac, "plain"),
                                                ("smc_sac", _core.SmcSac, "plain")])
def test_make_controller_builds_the_named_law_with_the_scenarios_config(name, cls, reading):
    sc = antisway.scenario1().replace(T=0.004, gains={"asmc_tde": {"Lambda": [2.0, 3.0]},
                                                      "smc_sac": {"Lambda": [11.0, 12.0]},
                                                      "tde_lqr": {"Q": [401.0, 40.0, 200.0, 200.0, 20.0, 20.0]}})
    c = make_controller(name, sc)
    assert type(c) is cls
    if reading is not None:
        assert c.reading == reading
    cfg = c.config
    assert cfg == sc.controller_config(family_of(name))
    assert cfg.T == 0.004 and cfg.nominal == sc.nominal
    assert (list(cfg.Q)[0] == 401.0) if cls is _core.TdeLqr else (list(cfg.Lambda) == ([2.0, 3.0] if cls is _core.AsmcTde
                                                                                       else [11.0, 12.0]))


@pytest.mark.parametrize("name, cls, kind", [("pd", _core.ShapedPd, "none"), ("zv_pd", _core.ShapedPd, "zv"),
                                             ("zvd_pd", _core.ShapedPd, "zvd"), ("ei_pd", _core.ShapedPd, "ei"),
                                             ("zv_asmc_tde", _core.ShapedAsmcTde, "zv"),
                                             ("zvd_asmc_tde", _core.ShapedAsmcTde, "zvd"),
                                             ("ei_asmc_tde", _core.ShapedAsmcTde, "ei")])
def test_make_controller_builds_the_shaped_loops(name, cls, kind):
    # the shaper's kind from the name's prefix, the loop's gains and period from the scenario
    sc = antisway.scenario1().replace(T=0.004, gains={"asmc_tde": {"Lambda": [2.0, 3.0]},
                                                      "shaped_pd": {"Kp": [600.0, 1100.0]}})
    c = make_controller(name, sc)
    assert type(c) is cls and c.name == name
    if cls is _core.ShapedPd:
        assert c.config.shaper.kind == kind and list(c.config.Kp) == [600.0, 1100.0]
        unshaped = lambda cfg: cfg.replace(shaper=cfg.shaper.replace(kind="none"))  # noqa: E731
        assert unshaped(c.config) == unshaped(sc.controller_config("shaped_pd"))  # all but the kind
    else:
        assert c.shaper.kind == kind and c.config == sc.controller_config("asmc_tde")
        assert list(c.config.Lambda) == [2.0, 3.0]
    assert c.period == 0.004
    assert (len(c.impulses["x"][0]) > 1) == (kind != "none")


# -- the bound controllers: a time stamp far ahead, the fault policy's max_time_step, copies and pickles


@pytest.mark.parametrize("ahead", [1e308, 10.0])
def test_one_time_stamp_far_ahead_is_bridged_like_any_bad_sample(ahead):
    ctrl = antisway.AsmcTde()
    ref = antisway.QuinticReference()
    q = np.zeros(6)
    t = 0.0
    for _ in range(50):
        out = ctrl.update(q, q, reference_sample(ref, t), t)
        t += 0.002
    held = out.force
    bad = ctrl.update(q, q, reference_sample(ref, t), t + ahead)
    assert bad.fault == core.MeasurementFault.TIME_JUMP and bad.status == core.ControlStatus.HOLDING_FORCE
    assert np.array_equal(bad.force, held)
    for _ in range(10):
        t += 0.002
        assert ctrl.update(q, q, reference_sample(ref, t), t).status == core.ControlStatus.OK


def test_max_time_step_is_a_fault_policy_field():
    f = next(x for x in core.FaultPolicy.fields() if x["name"] == "max_time_step")
    assert f["unit"] == "periods" and (f["lo"], f["hi"]) == (1.0, 1e6)
    assert core.FaultPolicy().max_time_step == 10.0
    with pytest.raises(antisway.ConfigError, match="max_time_step"):
        core.FaultPolicy(max_time_step=0.5)


@pytest.mark.parametrize("make, tde", [(antisway.AsmcTde, True), (lambda: antisway.SmcSac("model"), False),
                                       (antisway.TdeLqr, True)])
def test_copies_keep_the_full_state_and_pickle_refuses_a_used_controller(make, tde):
    a = ran_controller(make())
    b, c, fresh = copy.deepcopy(a), copy.copy(a), make()
    q, qd = np.full(6, 0.02), np.full(6, -0.3)
    r = antisway.ReferenceSample(pos=[0.1, 0.1])
    t = 40 * 0.002
    want = a.update(q, qd, r, t).force
    assert np.array_equal(b.update(q, qd, r, t).force, want)  # the TDE history came along
    assert np.array_equal(c.update(q, qd, r, t).force, want)
    if tde:  # SMC-SAC has no history to lose: only its fault state
        assert not np.array_equal(fresh.update(q, qd, r, t).force, want)  # what a config-only copy gives
    with pytest.raises(TypeError, match="cannot pickle a controller that has run"):
        pickle.dumps(a)
    a.reset()
    assert type(pickle.loads(pickle.dumps(a))) is type(a)


@pytest.mark.parametrize("make", [core.TdeLqr, core.AsmcTde, core.SmcSac, core.ShapedPd, core.ShapedAsmcTde])
@pytest.mark.parametrize("wild", [{"pos": [1e300, 0.0]}, {"pos": [0.0, 5000.0]}, {"vel": [0.0, 1e200]},
                                  {"acc": [3e294, 0.0]}])
def test_a_wild_reference_sample_is_a_fault_not_a_wild_force(make, wild):
    c = make()
    assert c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(), 0.0).status == core.ControlStatus.OK
    out = c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(**wild), 0.002)
    assert out.status == core.ControlStatus.HOLDING_FORCE
    assert out.fault == core.MeasurementFault.OUT_OF_RANGE
    assert np.all(np.abs(out.force) < 1e3)


def test_the_reported_sequence_gives_a_bounded_force():
    ref = core.OnlineReference()
    ref.reset([0.0, 0.0], 0.0)
    ref.set_goal([1e300, 0.0], 0.0, [30.0, 30.0])
    c = core.TdeLqr()
    for k in range(10):
        out = c.update(np.zeros(6), np.zeros(6), ref.sample(k * 0.002), k * 0.002)
        assert out.status == core.ControlStatus.OK and np.all(np.abs(out.force) < 1e3)


def test_a_running_controller_is_refused_to_other_threads():
    """A controller is not thread-safe: while a simulation runs it (GIL released), update(),
    reset() and a second simulation from another thread are refused, not raced."""
    import threading

    ctrl = antisway.AsmcTde()
    sc = antisway.scenario1().replace(duration=400.0)
    done = threading.Event()
    worker = threading.Thread(target=lambda: (antisway.simulate(sc, ctrl), done.set()))
    worker.start()
    refused = {"update": 0, "reset": 0, "simulate": 0}
    while not done.is_set():
        for what, call in (("update", lambda: ctrl.update(np.zeros(6), np.zeros(6), antisway.ReferenceSample(), 1.0)),
                           ("reset", ctrl.reset),
                           ("simulate", lambda: antisway.simulate(sc.replace(duration=0.01), ctrl))):
            try:
                call()
            except RuntimeError as e:
                assert "another thread" in str(e)
                refused[what] += 1
    worker.join()
    assert all(n > 0 for n in refused.values()), refused
    ctrl.update(np.zeros(6), np.zeros(6), antisway.ReferenceSample(), 1.0)  # free again afterwards


@pytest.mark.parametrize("name", ["asmc_tde", "tde_lqr"])
def test_update_takes_the_drives_force_report(name):
    """update(..., applied_force=...) moves f_hat from the command towards the report; NaN (or no
    argument) is no report, an infinite one is a non-finite sample."""
    q, qd, r = np.array([0, 0, 0.05, 0.05, 0.05, 0.05]), np.zeros(6), core.ReferenceSample()
    outs = []
    for report in (None, [np.nan, np.nan], [5.0, -5.0]):
        ctrl = make_controller(name, antisway.scenario1())
        first = ctrl.update(q, qd, r, 0.0)
        applied = None if report is None else np.asarray(report) + (0.0 if np.isnan(report[0]) else first.force)
        outs.append(ctrl.update(q, qd + 0.01, r, 0.002, applied_force=applied))
    assert np.array_equal(outs[0].f_hat, outs[1].f_hat)
    assert np.all(np.sign(outs[2].f_hat - outs[0].f_hat) == [1.0, -1.0])
    bad = make_controller(name, antisway.scenario1()).update(q, qd, r, 0.0, applied_force=[np.inf, 0.0])
    assert bad.fault == core.MeasurementFault.NON_FINITE
    with pytest.raises(ValueError, match="applied_force"):
        make_controller(name, antisway.scenario1()).update(q, qd, r, 0.0, applied_force=[1.0, 2.0, 3.0])


@pytest.mark.parametrize("name", ["asmc_tde", "smc_sac_model", "smc_sac_plain", "tde_lqr", "zvd_asmc_tde"])
def test_every_law_with_a_desired_acceleration_commands_a_speed(name):
    ctrl = make_controller(name, antisway.scenario1())
    out = ctrl.update(np.array([0, 0, 0.05, 0.05, 0.05, 0.05]), np.zeros(6), core.ReferenceSample(), 0.0)
    assert np.all(np.isfinite(out.speed))
    assert np.all(np.isnan(make_controller("zvd_pd", antisway.scenario1()).update(np.zeros(6), np.zeros(6), core.ReferenceSample(), 0.0).speed))


@pytest.mark.parametrize("name", ["asmc_tde", "smc_sac_model"])
def test_sliding_modes_told_their_drive_complete_scenario1_on_the_industrial_chain(name):
    """The paper's Scenario 1 with Table 1's gains on the industrial chain (industrial sensors and
    drive, Kalman): the scenario tells the laws their drive (limit.rate_limit, limit.lag); they
    complete with at most 1.3x the ideal chain's residual payload swing (both diverged within
    2.3 s when the TDE took the report with a fitted weight and the sign function ignored the
    drive)."""
    from antisway.sensing import sensing_chain
    sc = antisway.get_scenario("scenario1")
    industrial = sc.replace(**sensing_chain("industrial"))
    assert industrial.controller_config("asmc_tde").limit.lag[1] == 0.02
    ideal = antisway.simulate(sc, name).metrics().residual_payload_swing_rad
    r = antisway.simulate(industrial, name)
    assert r.completed, r.message
    assert r.metrics().residual_payload_swing_rad <= 1.3 * ideal

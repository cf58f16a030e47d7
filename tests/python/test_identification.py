"""What identify() makes of a log that lacks a signal (antisway.identification): each piece on a
short run, without the identification experiments of test_identify.py."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import antisway
from antisway import crane_scenario, sensing_chain
from antisway.identification import _axis_force, log_from_result


def test_a_log_without_the_applied_force_takes_the_command_through_the_drives_fitted_lag():
    """A drive that logs its command but not the force it applied (no F_x column): the force
    balance is given the command through the lag that the trolley's response shows, which is
    the applied force within a few per cent; the applied force itself where the log has it."""
    sc = crane_scenario("lab")
    sc = sc.replace(**sensing_chain("industrial", crane=sc.plant)).replace(duration=20.0)
    run = antisway.simulate(sc, "pd")
    assert run.success, run.message
    log = log_from_result(run)
    hook = log.angles[:, 0]
    latency = sc.sensors.latency[2]  # the angle readings' (identify() takes the pendulum fit's)
    np.testing.assert_array_equal(_axis_force(log, 0, hook, latency), log.applied[:, 0])
    applied = log.applied[:, 0]
    rebuilt = _axis_force(dataclasses.replace(log, applied=None), 0, hook, latency)
    assert rebuilt is not None and rebuilt.shape == applied.shape
    # the command itself is off by the lag (0.27 N rms here); the rebuilt force is within 0.03 N
    off = np.sqrt(np.mean((log.command[:, 0] - applied) ** 2))
    err = np.sqrt(np.mean((rebuilt - applied) ** 2))
    assert err < 0.05 * np.sqrt(np.mean(applied ** 2)) and err < 0.2 * off, (err, off)
    assert _axis_force(dataclasses.replace(log, applied=None, command=None), 0, hook, latency) is None


def test_a_derived_estimates_uncertainty_is_the_fits_covariance_propagated_to_first_order():
    """The standard deviations identify() gives for what it derives from the pendulum fit (the
    rope lengths and masses from the mode frequencies) are the delta method's: sqrt(g' C g) with
    g the gradient at the estimate. A product's, a ratio's and a linear function's are exact."""
    from antisway.identification import _delta

    x = np.array([2.0, 3.0])
    cov = np.array([[0.01, 0.002], [0.002, 0.04]])
    for f, grad in ((lambda v: v[0] * v[1], [3.0, 2.0]), (lambda v: v[0] / v[1], [1 / 3.0, -2.0 / 9.0]),
                    (lambda v: 5.0 * v[0] - v[1] + 7.0, [5.0, -1.0])):
        g = np.array(grad)
        assert _delta(f, x, cov) == pytest.approx(np.sqrt(g @ cov @ g), rel=1e-6)
    assert _delta(lambda v: v[0] * v[1], x, np.zeros((2, 2))) == 0.0

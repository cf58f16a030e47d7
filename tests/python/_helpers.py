"""Helpers shared by several test files: a reference sample of a generator, a controller that has run."""

from __future__ import annotations

import numpy as np

import antisway


def reference_sample(ref, t):
    pos, vel, acc = ref.sample(t)
    return antisway.ReferenceSample(pos=pos, vel=vel, acc=acc)


def ran_controller(ctrl, n=40):
    ref = antisway.QuinticReference()
    rng = np.random.default_rng(1)
    for k in range(n):
        q = np.r_[ref.sample(k * 0.002)[0], 0.01 * rng.standard_normal(4)]
        ctrl.update(q, 0.1 * rng.standard_normal(6), reference_sample(ref, k * 0.002), k * 0.002)
    return ctrl

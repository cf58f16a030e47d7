"""The rope range of the scheduled designs, as Python sees it: [0, 0] by default (no range, the
fixed-length design), a grid of designs when given, equal configurations comparing equal, and a
clear error naming the field when it is not a range; in the simulator the Kalman filter given the
hoist encoder's length."""
import pickle

import numpy as np
import pytest

import antisway

CONFIGS = (antisway.TdeLqrConfig, antisway.ShaperConfig, antisway.EstimatorConfig)


@pytest.mark.parametrize("cls", CONFIGS)
def test_rope_range_defaults_to_none_and_compares_equal(cls):
    c = cls()
    assert np.array_equal(c.rope_range, [0.0, 0.0])
    assert c == cls() and pickle.loads(pickle.dumps(c)) == c
    ranged = cls(rope_range=[0.5, 2.5])
    assert ranged == cls(rope_range=[0.5, 2.5]) and ranged != c


def test_scheduled_tde_lqr_builds():
    ctrl = antisway.TdeLqr(antisway.TdeLqrConfig(rope_range=[0.5, 2.5]))
    assert np.array_equal(ctrl.config.rope_range, [0.5, 2.5])


@pytest.mark.parametrize("cls", CONFIGS)
@pytest.mark.parametrize("bad, field", [([0.0, 2.0], r"rope_range\[0\]"), ([2.0, 1.0], r"rope_range\[1\]"),
                                        ([2.0, 0.0], r"rope_range\[1\]"), ([-1.0, 2.0], r"rope_range\[0\]")])
def test_a_half_or_reversed_range_names_the_field(cls, bad, field):
    with pytest.raises(antisway.ConfigError, match=f"{cls.__name__}.{field}"):
        cls(rope_range=bad)



def _lowering_with_kalman(estimator_range):
    """4 s of Scenario 1 with the rope lowered 0.6 -> 0.8 m, the industrial sensors (the hoist
    encoder among them) and the Kalman estimator with the given rope range."""
    sc = antisway.scenario1()
    moves = [m.replace(rope_length=0.8) for m in sc.moves]
    limits = sc.reference_limits.replace(max_hoist_velocity=0.08, max_hoist_acceleration=0.1)
    sc = sc.replace(plant=sc.plant.replace(l1=0.6), nominal=sc.nominal.replace(l1=0.6), moves=moves,
                    reference_limits=limits, duration=4.0)
    sc = sc.replace(**antisway.sensing_chain("industrial", crane=sc.plant))
    return sc.replace(estimator=sc.estimator.replace(rope_range=estimator_range))


def test_the_simulator_gives_the_kalman_filter_the_hoist_encoders_length():
    # With a rope range the filter's model and gain follow the encoder's length, so its estimates
    # differ from the fixed-length filter's once the rope moves; before the rope moves (the
    # first samples, rope at the nominal 0.6 m, a node of both) they are the same.
    runs = [antisway.simulate(_lowering_with_kalman(rr), "tde_lqr") for rr in ([0.0, 0.0], [0.6, 0.8])]
    assert all(r.status_name == "completed" for r in runs)
    fixed, scheduled = (r.arrays["q_est"] for r in runs)
    assert np.allclose(fixed[:5], scheduled[:5], rtol=0.0, atol=1e-9)
    assert np.abs(fixed[-500:, 2:] - scheduled[-500:, 2:]).max() > 1e-7

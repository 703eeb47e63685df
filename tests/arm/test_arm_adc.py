"""The two A/D techniques of section 2.7.2 run by DAP programs: the software
binary search (ten trials of ~50 ms: about 0.5 s) and the hardware tracking A/D
following the operator's panel lever."""
import numpy as np
import pytest

from manipulator_model import constants as C

REST = list(C.REST_COUNTS)


def run_sad(arm, pots, wait_ms=51):
    rig = arm("sad.dap", initial_counts=pots)
    rig.deposit("TW", [-wait_ms])
    rig.log_ocps()
    rig.run(limit_s=2.0)
    return rig


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_software_ad_converges_in_ten_trials_in_half_a_second(arm, seed):
    rng = np.random.default_rng(seed)
    pots = [rng.uniform(a.lo_counts, a.hi_counts) for a in C.AXIS_TABLE]
    rig = run_sad(arm, pots)
    result = rig.examine("RSLT", 7)
    assert np.all(np.abs(np.array(result) - pots) <= 1.0), (result, pots)
    trials = [o for o in rig.ocps if o[0] == 6]           # one error word per trial
    assert len(trials) == 10
    assert 0.50 <= rig.seconds <= 0.52                    # ten 51 ms trials
    # Computer Control only for the 0.2 ms of each trial's output: the arm is
    # back in Manual mode and has not moved, the breaker held, no rule broken
    assert not rig.gpi.logic.computer_control
    assert rig.plant.pot_counts() == pytest.approx(pots, abs=0.001)
    assert not rig.plant.breaker_tripped and rig.plant.peak_current < 8.0
    assert rig.rules() == []


def test_software_ad_too_fast_is_wrong(arm):
    pots = [700.2, 300.7, 512.4, 100.1, 900.9, 20.3, 1000.6]
    rig = run_sad(arm, pots, wait_ms=10)
    result = rig.examine("RSLT", 7)
    assert rig.seconds < 0.11
    assert any(abs(r - p) > 1.0 for r, p in zip(result, pots))


def test_tracking_ad_follows_a_manual_lever_move(arm):
    rig = arm("track.dap")
    sr = C.AXIS_BY_NAME["SR"]
    rig.at(0.25, lambda: rig.lever("SR", 1.0))          # full lever, 42 counts/s
    rig.at(1.25, lambda: rig.lever("SR", 0.0))
    rig.log_ocps()
    rig.run(limit_s=5.0)
    log = rig.examine("LOG", 30)                         # SR buffer every ~100 ms
    times = [o[1] for o in rig.ocps if o[0] == 4]        # each read's OCP 04
    pots = [o[3]["counts"][3] for o in rig.ocps if o[0] == 4]
    assert len(times) == 30
    assert log[0] == REST[3] and log[1] == REST[3]        # before the move
    moved = pots[-1] - REST[3]
    assert moved == pytest.approx(sr.rate_counts * 1.0, abs=1.5)
    # tracking (50 counts/s) keeps up with SR (42 counts/s): never more than a
    # count or two behind the pot while the lever is held
    lag = [p - b for p, b in zip(pots, log)]
    assert max(abs(x) for x in lag) <= 2.0
    assert max(lag) > 0.5                                # it does lag a little
    # at rest again the buffer equals the pot to within the null dead zone
    assert abs(log[-1] - pots[-1]) < C.NULL_DEAD_ZONE
    assert rig.gpi.logic.buffers[3] == log[-1]
    others = [i for i in range(7) if i != 3]
    assert [rig.gpi.logic.buffers[i] for i in others] == [REST[i] for i in others]
    assert not rig.gpi.logic.computer_control and rig.rules() == []

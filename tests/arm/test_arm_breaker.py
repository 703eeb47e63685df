"""The 15 A breaker (section 2.4.1 note) against DAP programs: all seven axes
started at once from rest trip it; the report's 17 ms spacing does not.  The
peak current is the plant's own (the exact peak of its breaker current)."""
import numpy as np
import pytest

from manipulator_model import constants as C

REST = list(C.REST_COUNTS)
FAR = [r + 60 for r in REST]          # every motor to full drive


def run(arm, words, spacing_ms, run_ms=3000):
    rig = arm("spaced.dap")
    rig.deposit("OBUF", words)
    rig.deposit("SPC", [-spacing_ms])
    rig.deposit("RUNT", [-run_ms])
    rig.log_ocps()
    rig.run(limit_s=10.0)
    return rig


def test_all_seven_at_once_from_rest_trip_the_breaker(arm):
    rig = run(arm, FAR, 0, run_ms=500)
    plant = rig.plant
    assert plant.breaker_tripped and plant.trip_count == 1
    t_out = rig.ocps[-1][1]                     # the closing OCP 02, ~30 us after
    assert 0 < plant.trip_time - t_out <= 0.003         # within 3 ms of the output
    assert plant.peak_current > C.BREAKER.trip_amps
    # everything stops: the motors coast for their 30 ms and stand
    st = plant.state()
    assert st["drive"] == [0.0] * 7 and st["velocity_counts"] == [0.0] * 7
    assert np.all(np.abs(np.array(rig.pots) - REST) < 1.0)
    # the logic supply is separate: buffers and error lines still work
    assert rig.gpi.logic.buffers == FAR
    assert rig.gpi.logic.any_error()
    assert rig.rules() == []


def test_four_at_once_trip_three_hold(arm):
    four = REST[:3] + [r + 60 for r in REST[3:]]
    rig = run(arm, four, 0, run_ms=200)
    assert rig.plant.breaker_tripped
    three = REST[:4] + [r + 60 for r in REST[4:]]
    rig = run(arm, three, 0, run_ms=200)
    assert not rig.plant.breaker_tripped
    assert rig.plant.peak_current < C.BREAKER.trip_amps


def test_seventeen_ms_spacing_holds_and_every_axis_arrives(arm):
    words = [r + 30 for r in REST]
    rig = run(arm, words, 17, run_ms=4000)
    plant = rig.plant
    assert not plant.breaker_tripped
    assert 9.0 < plant.peak_current < 11.0       # hardware.md: 10.2 A
    t_close = rig.ocps[-1][1]                    # the peak comes while they start
    assert plant.peak_time < t_close
    assert np.allclose(rig.pots, words, atol=C.NULL_DEAD_ZONE)


@pytest.mark.parametrize("spacing_ms, trips", [(1, True), (5, False)])
def test_spacing_boundary(arm, spacing_ms, trips):
    rig = run(arm, FAR, spacing_ms, run_ms=100)
    assert rig.plant.breaker_tripped == trips

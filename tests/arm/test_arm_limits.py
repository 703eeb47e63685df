"""Limit switches against a DAP program: a set point beyond the travel drives the
axis onto its switch, where it stops with the error still showing; a set point back
inside the travel moves it off again."""
import pytest

from manipulator_model import constants as C

REST = list(C.REST_COUNTS)


@pytest.mark.parametrize("axis, start, beyond, back", [
    ("Z", 1010.0, 0o1777, 1000),        # upper switch at 1018.72 counts
    ("SR", 20.0, 0, 30),                # lower switch at 7.94 counts
])
def test_axis_stops_at_its_limit_switch_and_backs_off(arm, axis, start, beyond, back):
    a = C.AXIS_BY_NAME[axis]
    pots = [float(r) for r in REST]
    pots[a.index] = start
    rig = arm("stop.dap", initial_counts=pots)      # CC, OUT7, hand, run, OCP 00
    words = [round(p) for p in pots]
    words[a.index] = beyond
    rig.deposit("OBUF", words)
    rig.deposit("HAND", [0])
    rig.deposit("RUNT", [-1500])                    # long enough to reach the switch
    rig.log_ocps()
    rig.run(limit_s=3.0)
    st = rig.ocp_at("STOP")[3]                      # just before the OCP 00
    lo, hi = st["limit_switches"][a.index]
    end = a.hi_counts if beyond > start else a.lo_counts
    assert (lo, hi) == ((False, True) if beyond > start else (True, False))
    assert st["counts"][a.index] == pytest.approx(end, abs=1e-6)
    assert st["drive"][a.index] == 0.0              # the switch opened the motor
    above, below = st["null_lines"][a.index]
    assert (above, below) == ((True, False) if beyond > start else (False, True))
    # other axes untouched, no trip
    others = [i for i in range(7) if i != a.index]
    assert [st["counts"][i] for i in others] == [pots[i] for i in others]
    assert not rig.plant.breaker_tripped

    # motion back into range is allowed: a new program brings it to 'back'
    rig2 = arm("move.dap", initial_counts=rig.pots)
    words2 = [round(p) for p in rig.pots]
    words2[a.index] = back
    rig2.deposit("OBUF", words2)
    rig2.run(limit_s=5.0)
    rig2.run(limit_s=2.0)
    assert abs(rig2.pots[a.index] - back) < C.NULL_DEAD_ZONE
    assert rig2.plant.limit_switches()[a.index] == (False, False)

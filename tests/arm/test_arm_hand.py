"""Grip and rotation timing commanded through the hand register by a DAP program
(Table 2-1: grip 120 in/min over 0..4 in, rotation 50 rpm)."""
import pytest

from manipulator_model import constants as C

GRIP_RATE = C.HAND.grip_rate             # 2 in/s
ROT_RATE = C.HAND.rotation_rate          # 300 deg/s
STEP = C.PLANT_MAX_STEP


def run_hand(arm, word, ms, grip=0.0):
    rig = arm("hand.dap", plant_kw={"grip": grip})
    rig.deposit("H1", [word])
    rig.deposit("T1", [-ms])
    rig.log_ocps()
    rig.run(limit_s=10.0)
    on, off = rig.ocp_at("ON")[1], rig.ocp_at("OFF")[1]
    return rig, off - on


@pytest.mark.parametrize("ms", [250, 1000, 1500])
def test_grip_opens_at_120_in_per_min(arm, ms):
    rig, held = run_hand(arm, C.HAND_OPEN, ms)
    assert held == pytest.approx(ms / 1000, rel=0.005)        # WAIT: ~996 us per ms
    assert rig.plant.grip == pytest.approx(GRIP_RATE * held, abs=GRIP_RATE * 2 * STEP)
    assert rig.plant.rotation == 0.0
    assert rig.gpi.logic.hand == 0 and rig.rules() == []


def test_grip_full_open_takes_2_s_and_stops_at_4_in(arm):
    rig, held = run_hand(arm, C.HAND_OPEN, 2500)
    assert rig.plant.grip == C.HAND.grip_max
    assert C.HAND.grip_max / GRIP_RATE == 2.0


def test_grip_closes_at_the_same_rate(arm):
    rig, held = run_hand(arm, C.HAND_CLOSE, 1000, grip=4.0)
    assert rig.plant.grip == pytest.approx(4.0 - GRIP_RATE * held, abs=GRIP_RATE * 2 * STEP)
    rig, held = run_hand(arm, C.HAND_CLOSE, 2100, grip=4.0)
    assert rig.plant.grip == 0.0


@pytest.mark.parametrize("word, sign", [(C.HAND_CCW, 1), (C.HAND_CW, -1)])
def test_rotation_50_rpm(arm, word, sign):
    rig, held = run_hand(arm, word, 500)
    assert rig.plant.rotation == pytest.approx(sign * ROT_RATE * held, abs=ROT_RATE * 2 * STEP)
    assert rig.plant.grip == 0.0


def test_grip_and_rotate_together_and_both_grip_relays_cancel(arm):
    rig, held = run_hand(arm, C.HAND_OPEN | C.HAND_CW, 500)
    assert rig.plant.grip == pytest.approx(GRIP_RATE * held, abs=0.005)
    assert rig.plant.rotation == pytest.approx(-ROT_RATE * held, abs=0.7)
    rig, held = run_hand(arm, C.HAND_OPEN | C.HAND_CLOSE, 500, grip=1.0)
    assert rig.plant.grip == 1.0

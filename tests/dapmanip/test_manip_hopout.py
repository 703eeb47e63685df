"""HOPOUT end to end on the simulated arm: Figures 3-16 and 3-18 (report 3.3.4.2),
hand increments in X and in Z from one documented start, read back from the plant."""
import numpy as np
import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from manipulator_model import handopt as H
from manipulator_model import kinematics as K
from test_manip_grid import hv_units, mv_units

#: The start of the figures (choice; Figures 3-16/3-18 are lost): the bridge 20 in
#: to +X, the upper arm 30 degrees out, the forearm 60, the hand horizontal.
START = [30.0, 60.0, 90.0, 0.0, 20.0, 0.0, 0.0]
INCREMENTS = [(-30, 0), (-40, 0), (-50, 0), (0, 20), (0, 30), (0, 40), (0, 50)]


@pytest.mark.slow
@pytest.mark.parametrize("dx,dz", INCREMENTS)
def test_hopout_reaches_the_goal_faster_than_with_sp_ep_held(dx, dz):
    s = ArmSession(initial_counts=list(K.units_to_counts(START)))
    s.call("CIHV")
    fhv = s.get_signed("IHV", 5)
    fhv[0] += dx * 128
    fhv[2] += dz * 128
    s.put("FHV", fhv)
    r = s.call("HOPOUT", limit_s=120)
    assert r.a == 0
    assert s.gpi.reports == []
    goal = np.array(hv_units(fhv))
    fmv = mv_units(s.get_signed("FMV", 7))
    # the program's solution is the goal (equation 3), to its word resolution
    assert np.max(np.abs(K.forward(fmv)[:3] - goal[:3])) < 0.05
    # FBUF's whole counts: each axis within half a count of the solution
    buffers = np.array(s.gpi.logic.buffers, dtype=float)
    assert np.max(np.abs(buffers - K.units_to_counts(fmv))) <= 0.5 + 1e-6
    # ETST's arrival: every axis inside the null detector's dead zone; then the
    # servo creeps on into the amplifier's dead band and the arm comes to rest
    assert np.max(np.abs(buffers - np.array(s.plant.pot_counts()))) <= C.NULL_DEAD_ZONE
    s.idle(1.0)
    assert s.plant.at_rest
    pots = np.array(s.plant.pot_counts())
    assert np.max(np.abs(buffers - pots)) < C.AMP_DEAD_BAND
    # the hand, read from the plant (its potentiometers), is at FHV within the
    # claimed 0.1 in and 1 degree (measured 0.007-0.091 in, nearly all FBUF's rounding:
    # docs/hardware.md, "How close the hand gets")
    hand = K.forward_counts(pots)
    err = np.linalg.norm(hand[:3] - goal[:3])
    assert err < 0.1, err
    assert abs(hand[3] - goal[3]) < 1.0 and abs(hand[4] - goal[4]) < 1.0
    tmax = C.word_to_seconds(s.get_signed("TMAX")[0])
    held = H.held_time(mv_units(s.get_signed("IMV", 7)), goal)
    print(f"dHX {dx:+d} dHZ {dz:+d}: optimised {tmax:.2f} s, SP EP held "
          f"{'out of the working area' if held is None else f'{held:.2f} s'}, "
          f"hand {err:.3f} in from the goal (FBUF's counts "
          f"{np.linalg.norm(K.forward_counts(buffers)[:3] - goal[:3]):.3f} in)")
    assert held is None or tmax <= held + 1 / 128


def test_hopout_out_of_reach_types_a_message_and_nothing_moves():
    s = ArmSession(initial_counts=list(K.units_to_counts(START)))
    s.call("CIHV")
    buffers = list(s.gpi.logic.buffers)
    s.put("FHV", [C.inches_to_word(v) for v in (140.0, 100.0, -80.0)] + [0, 0])
    r = s.call("HOPOUT", limit_s=5)
    assert r.a == 2
    assert r.printed == "OUT OF REACH"
    s.idle(1.0)
    assert list(s.gpi.logic.buffers) == buffers
    assert not s.gpi.logic.computer_control

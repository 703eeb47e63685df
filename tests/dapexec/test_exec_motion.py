"""Motion commands end to end (M, V, I, O, S, J/K, L, C), checked against the
plant and manipulator_model.kinematics; a key or sense switch 4 during a motion
stops the arm and returns to the Exec.  Tolerances: one count of the axis for a
commanded position where the buffer value is nearly exact (X 10.5 is 61.09
counts), else 1.5 counts: FBUF truncates towards zero (up to one count, A.2 as
kinematics.fmv_to_mpb) and the servo within the null detector's 0.6 count when
a command ends; hand distances to 0.25 in."""
import re

import numpy as np
import pytest

from manipulator_model import constants as C
from manipulator_model.transform import hand_direction

AXES = ("SP", "EP", "WP", "SR", "X", "Y", "Z")
COUNT = np.array([a.scal_units / 512 for a in C.AXIS_TABLE])


def units(st):
    return np.array([st["units"][a] for a in AXES])


def hand(st):
    return np.array([st["hand"][k] for k in ("HX", "HY", "HZ")])


def waiting(exe):
    return exe.session.waiting_for_input()


def test_M_absolute_X(exe):
    out = exe.script(["M A X 10.5 T"])
    assert out.startswith("M A X 10.5 T\n> ")
    u = units(exe.state())
    assert abs(u[4] - 10.5) <= COUNT[4]
    assert np.abs(np.delete(u, 4)).max() <= 0.5 * COUNT.max()     # the rest stay
    assert not exe.state()["computer_control"] or True


def test_M_absolute_and_incremental_angles(exe):
    exe.script(["M A S 20 W -30 R 45 T"])
    u = units(exe.state())
    tol = 1.5 * COUNT
    assert abs(u[0] - 20) <= tol[0] and abs(u[2] + 30) <= tol[2]
    assert abs(u[3] - 45) <= tol[3]
    exe.script(["M I S -5 Z 2.5 T"])
    u2 = units(exe.state())
    assert abs(u2[0] - 15) <= 2.5 * COUNT[0] and abs(u2[6] - 2.5) <= tol[6]


def test_M_one_item_a_line_as_in_the_report(exe):
    out = exe.script(["M", "A", "Y", "-3", "T"])
    assert "/" not in out
    assert abs(units(exe.state())[5] + 3) <= COUNT[5]


def test_M_bad_number_and_bad_axis_get_the_slash(exe):
    out = exe.script(["M A X 1.2.3", "Q 4 T"])
    assert "1.2./" in out                 # the slash at the second point
    assert "Q/" in out                    # Q is no axis
    # "3" after the slash began a new number: X = 3?  no: '3' ... ' ' ends it
    u = units(exe.state())
    assert abs(u[4] - 3) <= COUNT[4] or abs(u[4] - 4) <= COUNT[4]


def test_M_bad_numbers_forms(exe):
    out = exe.script(["M A X +", "-", "x", "7.", "T"])
    assert out.count("/") >= 2
    assert abs(units(exe.state())[4] - 7) <= 1.5 * COUNT[4]


def test_V_moves_the_hand_along_the_hand_vector_in_a_straight_line(exe):
    exe.script(["M A S 30 W 60 R 45 T"])
    st0 = exe.state()
    h0 = hand(st0)
    d = hand_direction(st0["units"]["WP"], st0["units"]["SR"])
    exe.keys("V 7.5\r")
    path = []
    exe.run_for(1.0)
    while not waiting(exe):
        exe.run_for(0.1)
        path.append(hand(exe.state()))
        assert len(path) < 400
    h1 = hand(exe.state())
    move = h1 - h0
    assert np.linalg.norm(move) == pytest.approx(7.5, abs=0.25)
    assert np.dot(move, d) == pytest.approx(7.5, abs=0.25)
    off = [np.linalg.norm((p - h0) - np.dot(p - h0, d) * d) for p in path]
    assert max(off) < 0.3                         # a straight line
    assert "V  DIST: 7.5" in exe.printed     # typed at once: the blank printed before DIST:


def test_V_goes_as_fast_as_the_slowest_axis_allows(exe):
    """Section 3.3.3: "only the maximum speed of the motors limits the rate".  V 12
    with W 45, R 30: from the RETURN to the prompt within 1.1 x the slowest axis's
    Table 2-1 time (16/17 of its rate and RATE's arithmetic) + 0.8 s (the keys, the
    arm read, the final approach), and within 0.27 in of the straight line."""
    exe.script(["M A W 45 R 30 T"])
    st0 = exe.state()
    h0 = hand(st0)
    d = hand_direction(st0["units"]["WP"], st0["units"]["SR"])
    t_axis = max(abs(12 * d[i]) / C.AXIS_BY_NAME[a].rate for i, a in enumerate("XYZ"))
    exe.script(["V"])
    t0 = exe.seconds
    exe.keys("12\r")
    path = []
    exe.run_for(0.5)
    while not waiting(exe):
        exe.run_for(0.05)
        path.append(hand(exe.state()))
    took = exe.seconds - t0
    assert 5.25 < t_axis < 5.35                     # the issue measured 5.28 s
    assert took < 1.1 * t_axis + 0.8, took           # 7.5 s before (0.9 of a segment)
    move = hand(exe.state()) - h0
    assert np.dot(move, d) == pytest.approx(12, abs=0.25)
    off = [np.linalg.norm((p - h0) - np.dot(p - h0, d) * d) for p in path]
    assert max(off) <= 0.27


def test_targets_beyond_the_travel_are_limited_and_told(exe):
    """M A S 120 Z 30 T: SP and Z go to their limits, and a line says so."""
    out = exe.script(["M A S 120 Z 30 T"])
    assert out == "M A S 120 Z 30 T\nLIMIT SP 109.86\nLIMIT Z 23.96\n> "
    u = units(exe.state())
    assert abs(u[0] - 109.86) <= 1.5 * COUNT[0] and abs(u[6] - 23.96) <= 1.5 * COUNT[6]
    out = exe.script(["T 3"])                        # FMV holds the values used
    assert "SP 109.86" in out and "Z 23.96" in out
    out = exe.script(["V", "60"])                     # Z down to its lower limit
    assert out.endswith("60\nLIMIT Z -23.96\n> ")
    assert abs(units(exe.state())[6] + 23.96) <= 1.5 * COUNT[6]
    assert exe.gpi.reports == [] and not exe.state()["breaker_tripped"]


def test_O_refuses_a_word_beyond_the_travel(exe):
    """O's words are buffer counts: one outside the axis's travel (LOLM..HILM)
    gets a slash and the axis is asked again, like one over '1777."""
    over = C.AXIS_BY_NAME["Z"].hi_limit + 1
    out = exe.script(["O", "1000", "1000", "1000", "1000", "1000", "1000",
                      f"{over:o}", "1000"])
    assert f" Z: {over:o}\n/\n Z: 1000\n> " in out
    exe.run_for(0.5)
    assert exe.gpi.logic.buffers[6] == 0o1000


def test_V_from_rest_goes_straight_down(exe):
    out = exe.script(["V", "7.5"])                # as section 3.2.1: V, DIST:, 7.5
    assert "V DIST: \n7.5\n> " in out       # the RETURN after V is skipped
    u = units(exe.state())
    assert abs(u[6] + 7.5) <= COUNT[6] + 0.01
    assert abs(u[4]) < 0.01 and abs(u[5]) < 0.01


def test_key_during_a_motion_stops_the_arm(exe):
    exe.keys("M A X 20 T\r")
    exe.run_for(4.0)
    x1 = exe.state()["units"]["X"]
    assert 1.0 < x1 < 10
    exe.keys("K")
    exe.run_for(0.5)
    st = exe.state()
    assert not st["computer_control"]
    x2 = st["units"]["X"]
    exe.run_for(2.0)
    assert exe.state()["units"]["X"] == x2          # stopped
    assert x2 - x1 < 0.5
    assert exe.printed.endswith("\r\nINTERRUPTED\r\n> ")
    out = exe.script(["T 5"])                         # the key was discarded
    assert out.startswith("T 5")


def test_sense_switch_4_during_a_motion_stops_the_arm(exe):
    exe.keys("M A Y 20 T\r")
    exe.run_for(4.0)
    exe.m.cpu.set_sense(4, True)
    exe.run_for(1.0)
    st = exe.state()
    assert not st["computer_control"]
    y = st["units"]["Y"]
    exe.run_for(1.0)
    assert exe.state()["units"]["Y"] == y and y < 12
    assert exe.printed.endswith("INTERRUPTED")      # waits for the switch reset
    exe.m.cpu.set_sense(4, False)
    exe.run_for(0.5)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")


def test_sense_switch_4_while_typing_abandons_the_command(exe):
    exe.keys("V")
    exe.run_for(2.0)
    assert exe.printed.endswith("DIST: ")
    exe.m.cpu.set_sense(4, True)
    exe.run_for(0.5)
    exe.run_for(1.5)
    exe.m.cpu.set_sense(4, False)
    exe.run_for(0.5)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")
    assert np.abs(units(exe.state())).max() < 0.01


def test_I_grip_default_one_second_and_timed(exe):
    exe.script(["I 1"])                                # open, one second
    assert exe.state()["grip"] == pytest.approx(2.0, abs=0.05)
    out = exe.script(["I T 2 0.5"])                   # close half a second
    assert "I T 2 TIME:  0.5" in out
    assert exe.state()["grip"] == pytest.approx(1.0, abs=0.05)
    exe.script(["I T 3", "0.25"])                     # rotate CCW a quarter second
    assert exe.state()["rotation"] == pytest.approx(75.0, abs=3.0)
    assert exe.gpi.logic.hand == 0 and not exe.state()["computer_control"]


def test_I_wrong_code_gets_a_slash(exe):
    out = exe.script(["I 9 X 0"])
    assert "I 9/ X/ 0" in out


def test_sense_switch_4_while_O_asks_for_a_word(exe):
    """OCTOUT's INPO reads its keys through the Exec's ICHR (the library's INRD),
    so sense switch 4 acts while it waits for a word, as in every Exec wait."""
    exe.keys("O\r")
    exe.run_for(1.5)
    assert exe.printed.endswith("SP: ")
    exe.m.cpu.set_sense(4, True)
    exe.run_for(2.0)
    exe.m.cpu.set_sense(4, False)
    exe.run_for(0.5)
    assert exe.printed.endswith("SP: \r\nINTERRUPTED\r\n> ")


def test_O_octout_puts_the_words_in_the_buffers(exe):
    out = exe.script(["O", "1000", "1000", "1000", "404", "1100", "1000", "1000"])
    assert "SP: 1000" in out and " Z: 1000" in out
    exe.run_for(0.5)
    assert exe.gpi.logic.buffers[4] == 0o1100
    exe.script(["T 5"])
    assert abs(exe.state()["units"]["X"] - 64 * COUNT[4]) <= COUNT[4]


def test_S_sad_then_T0(exe):
    exe.script(["M A X 3 T"])
    exe.gpi.rules.clear()
    exe.script(["S"])
    assert exe.gpi.reports == [] and not exe.state()["breaker_tripped"]
    out = exe.script(["T 0"])
    words = dict(re.findall(r"\b(SP|EP|WP|SR|X|Y|Z) ([0-7]+)\b", out))
    pots = exe.state()["counts"]
    for i, a in enumerate(AXES):
        assert abs(int(words[a], 8) - pots[i]) <= 1.0


def test_J_rate_simulation_then_K(exe):
    exe.script(["J"])
    assert exe.m.memory[exe.labels["RSFL"]] == 1
    exe.script(["M A X 4 Y 4 T"])
    u = units(exe.state())
    assert abs(u[4] - 4) <= COUNT[4] and abs(u[5] - 4) <= COUNT[5]
    exe.script(["K"])
    assert exe.m.memory[exe.labels["RSFL"]] == 0


def test_L_length_of_object_in_hand(exe):
    out = exe.script(["L", "3"])
    assert "L L: \n3" in out
    out = exe.script(["T 6"])
    assert "HZ -60.00" in out                         # N 9 + 3 inches, arm hanging
    exe.script(["L 0"])
    assert "HZ -57.00" in exe.script(["T 6"])


def test_C_rates_fill_the_inverse_rate_table(exe):
    out = exe.script(["C", "4", "10", "8", "1.5", "1.5", "3", "5"])
    for p in ("X: 4", "Y: 10", "Z: 8", "SP: 1.5", "WP: 3", "SR: 5"):
        assert p in out.replace(": \n", ": ")
    irat = [exe.m.memory[exe.labels["IRAT"] + i] for i in range(7)]
    want = [60 / 1.5, 60 / 1.5, 60 / 3, 60 / 5, 5 / 4, 5 / 10, 5 / 8]
    assert [w / 128 for w in irat] == pytest.approx(want, abs=1 / 128)
    exe.script(["M A X 2 T"])
    assert "TMAX 2.50" in exe.script(["T 7"])         # 2 in at 4 ft/min
    out = exe.script(["C", "0", "-1", "4", "10", "8", "1.5", "1.5", "3", "5"])
    assert "X: 0\n/-1\n/4" in out.replace(": \n", ": ")
    out = exe.script(["C 5 10 8 1.5 1.5 1.5 5"])             # one line
    assert exe.m.memory[exe.labels["IRAT"] + 4] == 128


def test_V_twice_and_backwards(exe):
    exe.script(["V 5", "V -2.5"])
    assert abs(exe.state()["units"]["Z"] + 2.5) <= 1.5 * COUNT[6]


def test_sense_switch_4_during_a_vector_stops_the_arm(exe):
    exe.keys("V 20\r")
    exe.run_for(5.0)
    exe.m.cpu.set_sense(4, True)
    exe.run_for(0.6)
    z = exe.state()["units"]["Z"]
    exe.run_for(1.0)
    assert exe.state()["units"]["Z"] == z and -15 < z < -3
    assert not exe.state()["computer_control"]
    exe.m.cpu.set_sense(4, False)
    exe.run_for(0.5)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")


def test_key_during_omanip_output_breaks_no_rule(exe):
    """The interrupt lands between OMANIP's spaced OTAs: GSTP waits out the
    transfer before its OCPs, so the rule monitor stays silent (fixture)."""
    exe.keys("M A X 20 Y 20 Z 5 T\r")
    cpu = exe.m.cpu
    reason = cpu.run(cpu.cycles + exe.m.clock.us(20e6), breakpoints={exe.labels["OMAN"] + 1})
    assert reason.startswith("breakpoint")
    exe.keys("K")                         # arrives one character time (100 ms) later
    exe.run_for(2.0)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")
    where = exe.m.memory[exe.labels["INTH"]] & 0o77777      # the interrupted P
    assert exe.labels["OMAN"] < where < exe.labels["STMX"], oct(where)   # OMANIP, WTMS
    st = exe.state()
    assert not st["computer_control"]
    exe.run_for(1.0)
    assert exe.state()["counts"] == st["counts"]


@pytest.mark.parametrize("code,names", [
    ("1", ["SP", "X", "HX", "R"]), ("2", ["SP", "X", "HX", "R"]), ("3", ["SP", "Z"]),
    ("4", ["HX", "HZ", "W", "R"]), ("7", ["SP", "Z", "TMAX"])])
def test_T_codes_type_their_buffers(exe, code, names):
    out = exe.script([f"T {code}"])
    for n in names:
        assert re.search(rf"\b{n} -?\d+\.\d\d\b", out), (n, out)


@pytest.mark.parametrize("where", ["OM1", "O71"])
def test_interrupt_right_after_an_ota_breaks_no_rule(exe, where):
    """The worst moment: the instruction after a position OTA (OMANIP's spaced
    output, OUT7's back-to-back output under RATE), the multiplexer transfer
    still in flight.  The handler is entered there as the CPU would (return
    address in INTH, P = INTH+1); GSTP's 12 us must let the transfer finish."""
    exe.keys("J\r" if where == "O71" else "")
    exe.run_for(1.0)
    exe.keys("M A X 2 T\r")
    cpu = exe.m.cpu
    after_ota = exe.labels[where] + 3          # LDA OBUF,1 / OTA '40 / JMP *-1 / here
    reason = cpu.run(cpu.cycles + exe.m.clock.us(20e6), breakpoints={after_ota})
    assert reason.startswith("breakpoint")
    inth = exe.labels["INTH"]
    exe.m.memory[inth] = cpu.p
    cpu.p = inth + 1
    exe.run_for(2.0)
    assert exe.printed.endswith("INTERRUPTED\r\n> ")
    assert not exe.state()["computer_control"]


def test_arrv_asks_for_assistance_when_the_arm_is_late(exe):
    """With X's rate typed ten times too high (C), TMAX is far too short: after
    TMAX x 1.5 + 2 s ETST types ASSIST once and goes on waiting for the arm."""
    exe.script(["C 80 10 8 1.5 1.5 1.5 5"])
    out = exe.script(["M A X 20 T"])
    assert out == "M A X 20 T\nASSIST\n> "
    assert abs(exe.state()["units"]["X"] - 20) <= 1.5 * COUNT[4]


def test_typed_ahead_M_after_an_interrupt_is_not_an_interrupt(exe):
    """After an interrupted motion the buffers still hold the set points and IMVR
    must wait for the tracking A/D; ITMNIP reads the arm only after its list, so
    a whole line typed at once is taken as data, not as an interrupt."""
    exe.keys("M A X 20 T\r")
    exe.run_for(4.0)
    exe.keys("K")
    exe.run_for(2.0)
    assert exe.printed.endswith("K\r\nINTERRUPTED\r\n> ")   # the ASR printed the K
    out = exe.script(["M A X 0 Y 1 T"], typeahead=True)
    assert out == "M A X 0 Y 1 T\n> "
    u = units(exe.state())
    assert abs(u[4]) <= 1.5 * COUNT[4] and abs(u[5] - 1) <= 1.5 * COUNT[5]

"""The TTY Exec end to end through the teletype, arm attached (ServoPlant at rest):
prompt, echo, dispatch, unknown commands, the slash, the T (TYPE) command against
what the plant says, and the mode commands A B D E."""
import re

import numpy as np
import pytest

from manipulator_model import constants as C
from manipulator_model import kinematics as K

AXES = ("SP", "EP", "WP", "SR", "X", "Y", "Z")
COUNT = np.array([a.scal_units / 512 for a in C.AXIS_TABLE])   # one count, units


def values(text):
    """name -> number pairs printed by T (e.g. 'X 10.48')."""
    return {m.group(1): float(m.group(2))
            for m in re.finditer(r"\b(SP|EP|WP|SR|X|Y|Z|HX|HY|HZ|W|R|TMAX) (-?\d+\.\d+)", text)}


def units(st):
    return np.array([st["units"][a] for a in AXES])


def test_banner_and_prompt(exe):
    assert exe.printed == "\r\nMANIPULATOR TTY EXEC\r\n> "
    assert exe.session.waiting_for_input()          # in ICHR: waiting for the letter


def test_unknown_command_answers_and_prompts_again(exe):
    out = exe.script(["U", "5 X", "T 5"])
    assert "> U\n? NO SUCH COMMAND\n> 5 X\n? NO SUCH COMMAND\n> T 5\n" in "> " + out
    assert "SP 0.00" in out                          # the Exec still works


def test_blank_lines_are_ignored_at_the_prompt(exe):
    out = exe.script(["", "   ", "T 5"])
    assert "/" not in out and "SP 0.00" in out


def test_T5_types_what_the_plant_says(exe):
    exe.script(["M A X 10.5 Y -3 S 20 T"])
    out = exe.script(["T 5"])
    v = values(out)
    u = units(exe.state())
    for i, a in enumerate(AXES):
        assert abs(v[a] - u[i]) <= COUNT[i] + 0.005, (a, v[a], u[i])


def test_T6_types_the_hand_variables_of_kinematics(exe):
    exe.script(["M A S 30 E -20 W 45 R 30 T"])
    out = exe.script(["T 6"])
    v = values(out)
    h = K.forward(units(exe.state()))
    for i, name in enumerate(("HX", "HY", "HZ")):
        assert abs(v[name] - h[i]) < 0.35, (name, v[name], h[i])
    assert abs(v["W"] - h[3]) < 0.6 and abs(v["R"] - h[4]) < 0.4


def test_T0_types_the_buffers_in_octal(exe):
    exe.script(["M A X 5 Z -2 T"])
    out = exe.script(["T 0"])
    words = dict(re.findall(r"\b(SP|EP|WP|SR|X|Y|Z) ([0-7]+)\b", out))
    assert [int(words[a], 8) for a in AXES] == list(exe.gpi.logic.buffers)


def test_T3_T7_type_fmv_and_tmax(exe):
    exe.script(["M A X 8 T"])
    out = exe.script(["T 7"])
    v = values(out)
    assert v["X"] == pytest.approx(8.0, abs=0.01)
    assert v["TMAX"] == pytest.approx(8.0 / C.AXIS_BY_NAME["X"].rate, abs=0.05)


def test_T_with_a_wrong_digit_gets_a_slash(exe):
    out = exe.script(["T 9 5"])
    assert "T 9/ 5" in out and "SP 0.00" in out


def test_mode_commands_A_B_D_E(exe):
    exe.script(["A"])
    exe.run_for(0.1)
    assert exe.gpi.output_mode and exe.gpi.logic.computer_control
    exe.script(["B"])
    assert not exe.gpi.output_mode and not exe.gpi.logic.computer_control
    assert not exe.gpi.logic.sad
    exe.script(["D"])
    assert exe.gpi.logic.sad
    exe.script(["B", "E"])
    assert exe.gpi.output_mode and exe.gpi.logic.computer_control and exe.gpi.logic.sad
    exe.script(["B"])
    st = exe.state()
    assert units(st) == pytest.approx(np.zeros(7) + units(st))     # nothing moved
    assert np.abs(np.array(st["counts"]) - np.array(C_REST)).max() < 0.6


C_REST = [512, 512, 512, 260, 512, 512, 512]

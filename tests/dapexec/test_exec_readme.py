"""The worked example of the project README ("A worked example") is what the program
really prints: the keystrokes are replayed and the transcript compared with the
README's block (its right-hand notes, after three or more blanks, stripped)."""
import re

import pytest

from execrun import ExecRun
from tools.boot import ROOT

#: typed after the interrupted part, each when the program waits (F, G, H: part 2)
HAND_KEYS = ["F A T1\r", "60\r", "80\r", "-20\r", "20\r", "-70\r", "F T\r", "G\r",
             "40\r", "30\r", "-60\r", "90\r", "90\r", "T 6\r", "H I X -10 Z 5 T\r",
             "T 6\r", "G\r", "150\r", "0\r",
             "0\r", "0\r", "0\r", "F R T2\r", "F I\r"]
# each item typed when the program waits for input (after a prompt such as DIST:)
KEYS = ["T 5\r", "V", "7.5\r", "T 5\r", "M A X 10.5 Y -3 T\r", "T 6\r", "M I X 1O",
        "10.5 T\r", "I 1\r", "L", " 2.5\r", "T 6\r", "U\r", "V", " 12\r"]


def readme_example():
    text = (ROOT / "README.md").read_text()
    block = text.split("### A worked example", 1)[1].split("\n\n", 2)[2]
    lines = []
    for line in block.split("\n"):
        if not line.startswith("    "):
            break
        lines.append(re.split(r" {3,}", line[4:])[0].rstrip())
    return lines


def test_readme_example_block_is_found():
    want = readme_example()
    assert want[0] == "MANIPULATOR TTY EXEC" and len(want) > 15


@pytest.mark.slow
def test_readme_worked_example_is_real():
    r = ExecRun()

    def key(t, s=2.0):
        r.keys(t)
        r.run_for(s)
        while not r.session.waiting_for_input():
            r.run_for(0.5)

    for k in KEYS[:-1]:
        key(k)
    r.keys(KEYS[-1])
    r.run_for(4.0)
    r.keys("\r")                       # RETURN during the motion: the carriage is home
    r.run_for(2.0)
    key("T 5\r")
    for k in HAND_KEYS:
        key(k)
    got = [ln.rstrip() for ln in r.printed.replace("\r", "").split("\n")][1:]
    want = readme_example()
    assert got[:len(want)] == want
    assert r.gpi.reports == []

"""`ddp116 profile` charges every cycle of a run to a subroutine."""
import re

import pytest

from tools.boot import ROOT
from tools.cli import main

DEMO = str(ROOT / "dap_src" / "demo" / "hello.dap")


def test_profile_of_the_demo(tmp_path):
    out = tmp_path / "p.txt"
    assert main(["profile", DEMO, "--keys", "ab", "--output", str(out)]) == 0
    rows = {line.split()[0]: line.split() for line in out.read_text().splitlines()[1:]}
    assert set(rows) >= {"OUT", "IN", "CRLF", "TYPE", "total"}
    # CRLF: at the start and before the first prompt (after a RETURN, which the
    # ASR prints itself, the demo types only the line feed)
    assert int(rows["CRLF"][1]) == 2
    assert int(rows["TYPE"][1]) == 1
    # the teletype routines take almost all the time: they wait for the printer/keys
    cyc = {name: float(r[-3]) for name, r in rows.items()}     # the cycles column
    total = cyc.pop("total")
    assert cyc["OUT"] + cyc["IN"] > 0.99 * total
    cycles = sum(cyc.values())
    assert abs(cycles - total) < 1e-6


@pytest.mark.slow
def test_profile_prints_the_hand_control_budgets(tmp_path):
    """GRID within 80 ms, HOPOUT's computation (here with an obstacle to check the
    path against) within 2 s: measured from the run, printed under the table."""
    out = tmp_path / "p.txt"
    assert main(["profile", "--keys", "F A T1 30 50 -15 15 -48\nG 20 0 -50 90 0",
                 "--time", "100", "--output", str(out)]) == 0
    lines = out.read_text().splitlines()
    grid = [ln for ln in lines if ln.startswith("budget: GRID")]
    hop = [ln for ln in lines if ln.startswith("budget: HOPOUT")]
    assert len(grid) == 1 and len(hop) == 1
    ms = float(re.search(r"longest ([\d.]+) ms", grid[0]).group(1))
    assert 20 < ms <= 80 and "OVER" not in grid[0]
    ms = float(re.search(r"longest ([\d.]+) ms", hop[0]).group(1))
    assert ms <= 2000 and "OVER" not in hop[0]

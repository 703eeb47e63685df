"""Cycle-timing regression cases for the whole control program (TTY Exec and
commands), end to end through the teletype with the arm attached.

Each case boots a fresh machine and runs to the first wait for input (ICHR with
no key on its way), then types its lines one at a time, each at the exact
instruction where the program starts waiting (a breakpoint at ICHR), and records
the DDP-116 cycles from the start to the last wait: teletype character times,
arm motions and every instruction included.  golden_cycles.json holds the
numbers; ``python3 -m tests.dapexec.regen_golden`` rewrites it (commit the JSON
with the change that moved them, saying why).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(__file__))

from emulator.devices.tape import TapeImage  # noqa: E402
from execrun import ExecRun  # noqa: E402
from tools import tasktape as tt  # noqa: E402
from tests.goldens import GoldenFile  # noqa: E402

GOLDEN = Path(__file__).with_name("golden_cycles.json")

#: name -> the lines typed (the boot case types none)
CASES: dict[str, list[str]] = {
    "boot": [],
    "T 5": ["T 5"],
    "T 0": ["T 0"],
    "T 6": ["T 6"],
    "unknown U": ["U"],
    "A then B": ["A", "B"],
    "M A X 10.5 T": ["M A X 10.5 T"],
    "M I S 20 W -30 T": ["M I S 20 W -30 T"],
    "V 7.5": ["V 7.5"],
    "I 1": ["I 1"],
    "I T 3 0.5": ["I T 3 0.5"],
    "L 3, T 6": ["L 3", "T 6"],
    "M A X 1.2.3 slash": ["M A X 1.2.3", "4 T"],
    "F A, F T, F R": ["F A T1", "30", "50", "-15", "15", "-48", "F T", "F R XX", "F R T1"],
    "G": ["G", "20", "0", "-50", "90", "0"],
    "G out of reach": ["G", "150", "0", "0", "0", "0"],
    "H I X -10 Z 5 T": ["H I X -10 Z 5 T"],
    "H A W 30 Y 6 T, H slash": ["H A W 30 Y 6 T", "H Q A S X 1 T"],
    "G over an obstacle (SUBG)": ["F A T1 13.1 19.6 -14.3 5.2 -36.9",
                                  "G 32.8 -9.1 -56 0 0"],
    "P M": ["P M"],
    "P L, P V 7.5": ["P L 8 2 -3 10 30 15 -10", "P V 7.5"],
    "R manip, grip, wait, tty": ["R"],
    "R, Q after the end of tape": ["R", "Q"],
    "N R x4, N T, N P": ["N R 10 5 -40 0", "N R 18 5 -40 1", "N R 10 13 -40 2",
                         "N R 10 5 -32 3", "N T", "N P"],
}

#: name -> the task (tools/tasktape.py) in the reader for that case
TAPES: dict[str, str] = {
    "R manip, grip, wait, tty": "manip X 2 Y -1 Z 0 W 0 R 0 S 10 E 0\ngrip T 3 0.25\n"
                                "wait 0.5\ntty\n",
    "R, Q after the end of tape": "wait 0.25\n",
}


def waiting(r: ExecRun) -> bool:
    asr = r.m.asr
    return not (asr.output_mode and asr.busy or asr.keys_pending or asr.ready)


def run_to_wait(r: ExecRun, limit_s: float = 300.0) -> None:
    """Run until the program enters ICHR with no key queued or arriving."""
    cpu = r.m.cpu
    bps = {r.labels["ICHR"] + 1}
    limit = cpu.cycles + r.m.clock.us(limit_s * 1e6)
    while True:
        reason = cpu.run(limit, breakpoints=bps)
        if reason.startswith("breakpoint") and waiting(r):
            return
        if not reason.startswith("breakpoint"):
            raise AssertionError(f"no wait for input ({reason})")


def measure(name: str) -> int:
    r = ExecRun(boot_s=None)
    if name in TAPES:
        r.m.ptr.mount(TapeImage(tt.tape_bytes(tt.parse_task(TAPES[name])), name))
    run_to_wait(r)
    start = r.m.cpu.cycles if CASES[name] else 0
    for line in CASES[name]:
        r.keys(line + "\r")
        run_to_wait(r)
    assert r.gpi.reports == []
    return (r.m.cpu.cycles - start) // 2      # half-cycles -> cycles


def measure_all() -> dict:
    return {name: measure(name) for name in CASES}


_FILE = GoldenFile(GOLDEN)
load = _FILE.load
write = _FILE.write

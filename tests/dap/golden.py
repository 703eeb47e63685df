"""Cycle-timing regression cases for the DAP-16 library.

Each case calls one routine on fixed inputs in a fresh machine (so teletype state
and machine time start the same every time) and records the exact cost of the
call in DDP-116 cycles (JST + routine + return, teletype waits included) in
golden_cycles.json.  ``python3 -m tests.dap.regen_golden`` rewrites that file;
commit it with the change that moved the numbers, so the diff shows in review.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(__file__))

import harness  # noqa: E402
from tests.goldens import GoldenFile  # noqa: E402

GOLDEN = Path(__file__).with_name("golden_cycles.json")

B8 = ["DEC   8"]
MSG = [("MSG", "DEC", "5"), ("", "BCI", "3,DIST: ")]
DIVISOR = [("DVSR", "DEC", "1440")]

#: name -> keyword arguments of Session.call
CASES: dict[str, dict] = {
    "SRND a=5 b=040000": dict(entry="SRND", a=5, b=0o40000),
    "DIV 1000000/1440": dict(entry="DIV", a=1000000 >> 15, b=1000000 & 0x7FFF,
                             args=["DAC   DVSR"], data=DIVISOR),
    "DIV -1000000/1440": dict(entry="DIV", a=-1000000 >> 15, b=-1000000 & 0x7FFF,
                              args=["DAC   DVSR"], data=DIVISOR),
    "SINX2 0": dict(entry="SINX2", a=0),
    "SINX2 30deg": dict(entry="SINX2", a=683),
    "SINX2 90deg": dict(entry="SINX2", a=0o4000),
    "SINX2 -30deg": dict(entry="SINX2", a=-683),
    "SINX2 120deg": dict(entry="SINX2", a=2731),
    "COSX2 0": dict(entry="COSX2", a=0),
    "COSX2 60deg": dict(entry="COSX2", a=1365),
    "ATNX2 0.5": dict(entry="ATNX2", a=8192),
    "ATNX2 -1.0": dict(entry="ATNX2", a=-16384),
    "ATN2 (3,4)": dict(entry="ATN2", a=300, b=400),
    "ATN2 (4,-3)": dict(entry="ATN2", a=400, b=-300),
    "ATN2 (-1,-1)": dict(entry="ATN2", a=-100, b=-100),
    "MAOF": dict(entry="MAOF"),
    "MARS": dict(entry="MARS"),
    "OUT2 AB": dict(entry="OUT2", a=(0o301 << 8) | 0o302),
    "CRLF": dict(entry="CRLF"),
    "T2CR ER": dict(entry="T2CR", a=(0o305 << 8) | 0o322),
    "MSSG DIST:": dict(entry="MSSG", args=["DAC   MSG"], data=MSG),
    "IASR A": dict(entry="IASR", keys="A"),
    "INPO 1777": dict(entry="INPO", keys="1777\r", limit_s=5),
    "OUTO 01234": dict(entry="OUTO", a=0o1234),
    "INPT B8 7.5": dict(entry="INPT", args=B8, keys="7.5\r", limit_s=5),
    "INPT B8 -2.0": dict(entry="INPT", args=B8, keys="-2.0\r", limit_s=5),
    "INPT B8 X/2": dict(entry="INPT", args=B8, keys="X2\r", limit_s=5),
    "OUTP B8 7.5 d2": dict(entry="OUTP", a=960, args=["DEC   8", "DEC   2"]),
    "OUTP B8 -0.25 d3": dict(entry="OUTP", a=-32, args=["DEC   8", "DEC   3"]),
    "IANG 90": dict(entry="IANG", keys="90\r", limit_s=5),
    "IANG -45.5": dict(entry="IANG", keys="-45.5\r", limit_s=5),
    "TANG 90deg": dict(entry="TANG", a=0o4000),
    "TANG -30deg": dict(entry="TANG", a=-683),
}


def measure(name: str) -> float:
    return harness.Session().call(**CASES[name]).cycles


def measure_all() -> dict:
    return {name: measure(name) for name in CASES}


_FILE = GoldenFile(GOLDEN)
load = _FILE.load
write = _FILE.write

"""Cycle-timing regression cases for the manipulator I/O routines.

Each case builds a fresh machine + GPI + plant (so machine time, the 20 cps
clock's phase and the arm start the same every time), prepares the buffers,
calls one routine on fixed inputs and records the exact cost of the call in
DDP-116 cycles (JST + routine + return, every GPI and plant wait included) in
golden_cycles.json.  ``python3 -m tests.dapmanip.regen_golden`` rewrites that
file; commit it with the change that moved the numbers.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

sys.path.insert(0, os.path.dirname(__file__))

from armsession import ArmSession  # noqa: E402
from manipulator_model import constants as C  # noqa: E402
from tests.goldens import GoldenFile  # noqa: E402

GOLDEN = Path(__file__).with_name("golden_cycles.json")

POSE_COUNTS = [600.3, 400.7, 512.0, 300.4, 700.2, 100.1, 900.6]
POSE_UNITS = {"SP": 30, "EP": -40, "WP": 20, "SR": 60, "X": 10, "Y": -8, "Z": 5}
SMALL_UNITS = {"SP": 2, "EP": -3, "WP": 4, "SR": 6, "X": 0.5, "Y": -0.5, "Z": 0.25}


def fmv_words(units):
    return [C.degrees_to_word(units[a.name]) if a.kind == "angle"
            else C.inches_to_word(units[a.name]) for a in C.AXIS_TABLE]


def _simple(entry, counts=None, puts=(), before=(), keys=None, limit_s=5.0):
    def case():
        s = ArmSession(initial_counts=counts)
        for name, words in puts:
            s.put(name, words)
        for name in before:
            s.call(name, limit_s=limit_s)
        r = s.call(entry, keys=keys, limit_s=limit_s)
        assert s.gpi.reports == [], s.gpi.reports
        return r.cycles
    return case


POSE_FMV = [("FMV", fmv_words(POSE_UNITS))]
#: The hand position control cases: from POSE_COUNTS's arm, a goal 30 in to -X and
#: 10 in up of its hand, the hand horizontal, the azimuth 45 degrees (GRID, HOPOUT).
HAND_FHV = [("FHV", [C.inches_to_word(v) for v in (12.5, -20.0, -30.0)]
             + [C.degrees_to_word(90), C.degrees_to_word(45)])]
SMALL_FMV = [("FMV", fmv_words(SMALL_UNITS))]

#: name -> function returning the cycles of the measured call
CASES = {
    "IMVR rest": _simple("IMVR"),
    "IMVR pose": _simple("IMVR", POSE_COUNTS),
    "CIHV rest": _simple("CIHV"),
    "CIHV pose": _simple("CIHV", POSE_COUNTS),
    "FBUF pose": _simple("FBUF", puts=POSE_FMV),
    "SETMAX pose": _simple("SETMAX", puts=POSE_FMV, before=("IMVR",)),
    "OMANIP from manual": _simple("OMANIP", puts=POSE_FMV, before=("IMVR", "FBUF")),
    "ETST pose move": _simple("ETST", puts=POSE_FMV, before=("IMVR", "SETMAX", "FBUF",
                                                             "OMANIP"), limit_s=30),
    "OUTMAN small": _simple("OUTMAN", puts=SMALL_FMV, before=("IMVR",)),
    "RATE small": _simple("RATE", puts=SMALL_FMV, before=("IMVR", "SETMAX"),
                          limit_s=30),
    "SAD pose": _simple("SAD", POSE_COUNTS),
    "GRID pose": _simple("GRID", POSE_COUNTS, puts=HAND_FHV, before=("CIHV",)),
    "HOPOUT pose": _simple("HOPOUT", POSE_COUNTS, puts=HAND_FHV, before=("CIHV",),
                           limit_s=60),
    "OCTOUT rest": _simple("OCTOUT", keys="1000\r1000\r1000\r404\r1000\r1000\r1000\r",
                           limit_s=30),
}


def measure(name: str) -> float:
    return CASES[name]()


def measure_all() -> dict:
    return {name: measure(name) for name in CASES}


_FILE = GoldenFile(GOLDEN)
load = _FILE.load
write = _FILE.write

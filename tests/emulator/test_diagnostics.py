"""Honeywell's own verification tapes, run by the console monitor as h316 with 32K.

The diagnostic's teletype lines must appear exactly as in the transcript Adrian
Wise's emulator printed; only the number of pass lines completed before the limit
may differ (a different but faithful timing model).  The machine the run leaves
(half-cycles, instruction count, registers, all of memory, every interrupt's
instant) must be the one the interpreter alone leaves (translated blocks,
emulator/blocks.py, change nothing): diagnostics_golden.json, written by
``python3 -m tests.emulator.regen_diag_golden`` with blocks off.
"""
import hashlib
import io
import re
from array import array
from pathlib import Path

import pytest

from emulator.machine import Machine
from emulator.monitor import Monitor
from tests.goldens import GoldenFile
from tests.shared_data import TAPES, need

CASES = ("ab16_cct4", "ab16_cmt5", "o16_11t1")
GOLDEN = Path(__file__).with_name("diagnostics_golden.json")

PASS_LINE = re.compile(r"^(PS\s*\d+|END OF PASS|X16-08T1 PASS)")


def teletype_lines(text: str) -> list[str]:
    out = []
    for line in text.splitlines():
        if line.startswith("MON>") or "limit reached" in line or not line.strip():
            continue
        out.append(line.rstrip())
    return out


def run_script(name: str, blocks: bool = True) -> tuple[list[str], dict]:
    """The teletype lines and the machine's end state (sums of memory and interrupts)."""
    script = need(TAPES / "VT" / f"{name}.script")
    out = io.StringIO()
    m = Machine("h316", memory_words=32768, blocks=blocks)
    interrupts = []
    m.cpu.log_interrupts(interrupts)
    mon = Monitor(m, out=out)
    mon.run_script(script)
    state = dict(cycles=m.cpu.cycles, instructions=m.cpu.instructions,
                 registers=m.cpu.registers(),
                 memory=hashlib.sha1(array("H", m.memory).tobytes()).hexdigest(),
                 interrupts=len(interrupts),
                 interrupt_times=hashlib.sha1(repr(interrupts).encode()).hexdigest())
    return teletype_lines(out.getvalue()), state


def measure(name):
    """The golden: the interpreter alone."""
    return run_script(name, blocks=False)[1]


def load():
    return GoldenFile(GOLDEN).load()


def write(values):
    GoldenFile(GOLDEN).write(values)


def split(lines):
    return ([l for l in lines if not PASS_LINE.match(l)], [l for l in lines if PASS_LINE.match(l)])


@pytest.mark.slow
@pytest.mark.parametrize("name", CASES)
def test_verification_tape_prints_its_transcript(name):
    expected = teletype_lines(need(TAPES / "VT" / f"{name}.expected").read_text())
    ours, state = run_script(name)
    assert state == load()[name]
    exp_text, exp_pass = split(expected)
    our_text, our_pass = split(ours)
    assert our_text == exp_text
    assert our_pass, "the diagnostic completed no pass before the limit"
    n = min(len(our_pass), len(exp_pass))
    assert our_pass[:n] == exp_pass[:n]
    # everything it printed came in the transcript's order
    assert ours == [l for l in ours if l in expected]


def test_pass_lines_are_recognised():
    assert split(["CP IS 316", "PS  0001", "PS0002  000021  076117", "END OF PASS 000005000"]) == (
        ["CP IS 316"], ["PS  0001", "PS0002  000021  076117", "END OF PASS 000005000"])

"""The terminal session (tools/teletype.py): with --speed max, a machine that can only
wait for a key lets the host wait for the key too, instead of spinning through empty
slices of machine time; a machine with anything scheduled never waits on the host."""
import io
import os
import select
import sys

import pytest

from emulator.machine import Machine
from tools import teletype

WAIT_FOR_A_KEY = [0o070004,     # '1000  SKS '0004: skip when a key is ready
                  0o003000,     # '1001  JMP '1000
                  0o130004,     # '1002  INA '0004
                  0o000000]     # '1003  HLT


def session(monkeypatch, *, far_event=False, speed=None, key_after=3):
    """The wait-for-a-key program on a pipe for standard input; the key is written
    after ``key_after`` looks at the keyboard.  Returns (machine, the looks' timeouts)."""
    m = Machine("ddp116")
    m.memory[0o1000:0o1000 + len(WAIT_FOR_A_KEY)] = WAIT_FOR_A_KEY
    m.cpu.p = 0o1000
    if far_event:
        m.clock.at(1 << 40, lambda: None, "far away")
    r, w = os.pipe()
    monkeypatch.setattr(sys, "stdin", os.fdopen(r, "rb", buffering=0))
    waits = []
    real = select.select

    def look(rl, wl, xl, timeout):
        waits.append(timeout)
        if len(waits) == key_after:
            os.write(w, b"A")
        return real(rl, wl, xl, 0)           # the test itself never waits
    monkeypatch.setattr(teletype.select, "select", look)
    s = teletype.Session(m, None, speed=speed, out=io.StringIO(), escape_stops=True,
                         max_seconds=5.0)
    assert s.run() == "HLT"
    os.close(w)
    return m, waits


def test_waiting_for_a_key_with_nothing_scheduled_rests_the_host(monkeypatch):
    m, waits = session(monkeypatch)
    assert m.cpu.a == 0o301                  # the key was read ('A', bit 8 set)
    # the first slice runs before the loop is seen whole; every later look waits
    assert waits[1:3] == [teletype.SLICE_S] * 2 and len(waits) >= 3
    assert m.cpu.waited > 0


def test_a_scheduled_event_keeps_the_host_running(monkeypatch):
    m, waits = session(monkeypatch, far_event=True)
    assert m.cpu.a == 0o301
    assert set(waits) == {0}


@pytest.mark.parametrize("speed", [1.0, 1000.0])
def test_paced_runs_sleep_instead(monkeypatch, speed):
    _, waits = session(monkeypatch, speed=speed, key_after=2)
    assert set(waits) == {0}

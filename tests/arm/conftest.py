"""Shared fixture of the CPU-driven arm tests.

A test assembles a small DAP-16 program with the project's assembler (the library
``programs/lib.dap`` -- WAIT, OUT7, IN7 -- goes in before the program's END card),
loads the words straight into memory, builds a DDP-116 with the GPI on '40 and a
ServoPlant at rest behind it, and runs the program to its HLT within a limit of
machine time::

    def test_x(arm):
        rig = arm("fig_2_10.dap", initial_counts=...)
        rig.deposit("OBUF", words)
        rig.run(limit_s=1.0)          # asserts the program halted
        assert rig.gpi.logic.buffers == words
"""
from __future__ import annotations

import functools
from pathlib import Path

import pytest

from assembler.assemble import assemble
from emulator.machine import Machine
from gpi_device import GPI
from manipulator_model.constants import dap_table_source
from manipulator_model.plant import ServoPlant

PROGRAMS = Path(__file__).parent / "programs"
LIB = (PROGRAMS / "lib.dap").read_text()


def program_source(name_or_text: str, lib: bool = True) -> tuple[str, str]:
    """(file name, text): a file under programs/ or an inline source; the library
    and the installation tables (constants.dap_table_source(): SCAL BIAS RATE RCNT
    LOLM HILM EABV EBLW) are inserted before the last END card."""
    if "\n" in name_or_text:
        name, text = "inline.dap", name_or_text
    else:
        name, text = name_or_text, (PROGRAMS / name_or_text).read_text()
    if lib:
        lines = text.rstrip("\n").split("\n")
        end = max(i for i, ln in enumerate(lines) if ln[5:8] == "END")
        text = "\n".join(lines[:end] + LIB.rstrip("\n").split("\n")
                         + dap_table_source().rstrip("\n").split("\n") + lines[end:]) + "\n"
    return name, text


@functools.lru_cache(maxsize=None)
def assemble_program(name_or_text: str, lib: bool = True):
    """The program assembled once per run (a Rig only reads it: words, symbols)."""
    result = assemble([program_source(name_or_text, lib)])
    assert result.ok, "\n".join(str(d) for d in result.diagnostics)
    assert result.start is not None, "the program's END card names no start"
    return result


class Rig:
    def __init__(self, result, plant, idle_skip=True, **gpi_kw):
        self.result = result
        self.m = Machine("ddp116", idle_skip=idle_skip)
        self.plant = plant
        self.gpi = self.m.bus.attach(GPI(plant, **gpi_kw))
        for addr, word in result.memory().items():   # direct load of the words
            self.m.memory[addr] = word
        self.start_address = result.start[0]
        self.started = False

    # --- symbols and memory ---------------------------------------------------
    def sym(self, name: str) -> int:
        return self.result.symbols[name].value

    def deposit(self, name: str, words) -> None:
        self.m.deposit(self.sym(name), [int(w) & 0xFFFF for w in words])

    def examine(self, name: str, count: int = 1) -> list[int]:
        return self.m.examine(self.sym(name), count)

    def signed(self, name: str) -> int:
        w = self.examine(name)[0]
        return w - 0x10000 if w & 0x8000 else w

    # --- running ----------------------------------------------------------------
    def run(self, limit_s: float = 5.0, breakpoints=(), expect: str | None = "HLT"):
        """Start at the program's start (or continue after a halt / breakpoint) and
        run until HLT, a breakpoint or ``limit_s`` more seconds of machine time."""
        cpu = self.m.cpu
        limit = cpu.cycles + self.m.clock.us(limit_s * 1e6)
        address = None if self.started else self.start_address
        self.started = True
        reason = self.m.start(address, limit=limit, breakpoints=set(breakpoints))
        if expect is not None:
            assert reason.startswith(expect), (reason, cpu.registers(),
                                               self.m.seconds)
        return reason

    def log_ocps(self):
        """From now on record every OCP on '40 as (function, seconds, address, plant
        state just before it acts) in ``self.ocps`` (the CPU's breakpoints are not
        used: see the report on inner_slow)."""
        self.ocps = []
        inner = self.gpi.ocp

        def ocp(fn, dev):
            self.ocps.append((fn, self.m.clock.seconds(), (self.m.cpu.p - 1) & 0o77777,
                              self.plant.state()))
            return inner(fn, dev)
        self.gpi.ocp = ocp
        return self.ocps

    def ocp_at(self, label: str):
        """The logged OCP made by the instruction at ``label``."""
        (hit,) = [o for o in self.ocps if o[2] == self.sym(label)]
        return hit

    def lever(self, axis, value) -> None:
        """The operator moves a panel lever now (machine time, never before the
        plant's own time: the logic may have advanced it to the end of an I/O
        instruction)."""
        t = max(self.m.clock.seconds(), self.plant._t_last)
        self.plant.set_lever(axis, value, t)

    def at(self, seconds: float, fn, name="test action"):
        """Schedule ``fn()`` at machine time ``seconds`` (a clock event)."""
        return self.m.clock.at(self.m.clock.us(seconds * 1e6), fn, name)

    @property
    def seconds(self) -> float:
        return self.m.seconds

    @property
    def pots(self) -> list[float]:
        return self.plant.pot_counts()

    def rules(self) -> list[int]:
        return [r.rule for r in self.gpi.reports]


@pytest.fixture
def arm():
    """Factory: ``arm(program, initial_counts=None, **gpi_kw) -> Rig`` with a
    ServoPlant at rest (REST_COUNTS unless initial_counts)."""
    def make(program: str, initial_counts=None, lib: bool = True, idle_skip=True,
             plant_kw=None, **gpi_kw) -> Rig:
        plant = ServoPlant(initial_counts=initial_counts, **(plant_kw or {}))
        return Rig(assemble_program(program, lib), plant, idle_skip, **gpi_kw)
    return make


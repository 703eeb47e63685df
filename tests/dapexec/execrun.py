"""Run the whole control program (tools/boot.py DEFAULT_PROGRAM) on an emulated
DDP-116 with the GPI and the arm attached (ServoPlant at rest), driven through the
teletype like an operator: one scripted line each time the program waits for input
(tools/teletype.Session), everything the ASR prints collected.

    r = ExecRun()                     # assembled, linked, loaded, started
    r.script(["T 5"])                 # type lines, run until the program waits again
                                      # (a key at a time, each when the program asks)
    r.printed, r.plant.state(), r.gpi.reports, r.seconds
"""
from __future__ import annotations

import functools
import io

from emulator.machine import Machine
from tools.arm import attach_arm, sync
from tools.boot import DEFAULT_PROGRAM, assemble_sources, deposit_image
from tools.teletype import Session


@functools.lru_cache(maxsize=None)
def program():
    """(image, labels) of the whole control program."""
    return assemble_sources(list(DEFAULT_PROGRAM), Machine("ddp116"))


class ExecSession(Session):
    """The teletype session, but "waiting for input" means what it says: the CPU is
    in ICHR's key loop (or in EXCK called from it, or in the library's IASR, which
    INPO uses) with no key on its way, so a
    scripted line is never typed into a running motion (where it would interrupt)."""

    def __init__(self, machine, labels, **kw):
        super().__init__(machine, None, **kw)
        self.loop = range(labels["ICH1"], labels["ILET"])      # ILET follows ICHR
        self.exck = range(labels["EXCK"], labels["GSTP"])      # GSTP follows EXCK
        self.ret = labels["ICH2"] + 1
        self.iasr = range(labels["IASR"] + 3, labels["IASR"] + 5)   # IASR's INA loop

    def _feed(self) -> None:
        """One item of ``lines`` (a key, or a whole line typed at once) each time
        the program waits for input."""
        if self.lines and self.waiting_for_input():
            self.m.asr.type(self.lines.pop(0))

    def waiting_for_input(self) -> bool:
        asr = self.m.asr
        if asr.output_mode or asr.busy or asr.keys_pending or asr.ready:
            return False
        p = self.m.cpu.p
        return (p in self.loop or p in self.iasr
                or (p in self.exck and self.m.memory[self.exck[0]] == self.ret))


class ExecRun:
    def __init__(self, boot_s: float | None = 10.0):
        self.m = Machine("ddp116")
        self.gpi, self.plant = attach_arm(self.m)
        self.image, self.labels = program()
        deposit_image(self.m, self.image)
        self.m.cpu.p = self.image.start
        self.out = io.StringIO()
        self.session = ExecSession(self.m, self.labels, speed=None, lines=[], out=self.out,
                                   interactive=False)
        if boot_s:
            self.run(boot_s)                   # banner and the first prompt

    # ---- running ---------------------------------------------------------------
    def run(self, max_s: float) -> str:
        self.session.max_seconds = max_s
        r = self.session.run()
        sync(self.m, self.gpi)
        return r

    def script(self, lines, max_s: float = 120.0, typeahead: bool = False) -> str:
        """Type ``lines`` and run until the program waits again after the last one;
        returns what was printed.  The operator types each key when the program
        waits for one, or with ``typeahead`` a whole line (and its RETURN) at once
        each time it waits: keys typed while it types are printed where they fall."""
        before = len(self.m.asr.printed)
        lines = [line + "\r" for line in lines]
        self.session.lines = lines if typeahead else [k for line in lines for k in line]
        reason = self.run(max_s)
        if reason != "script done":
            raise AssertionError(f"program did not come back for input ({reason}); "
                                 f"printed {self.printed_since(before)!r}")
        return self.printed_since(before)

    def keys(self, text: str) -> None:
        """Type keys now (no wait), e.g. a key during a motion."""
        self.m.asr.type(text)

    def run_for(self, seconds: float) -> None:
        self.session.lines = []
        self.m.run_for(self.m.clock.us(seconds * 1e6))
        sync(self.m, self.gpi)

    # ---- looking ---------------------------------------------------------------
    @property
    def printed(self) -> str:
        return bytes(self.m.asr.printed).decode("ascii", "replace")

    def printed_since(self, n: int) -> str:
        return bytes(self.m.asr.printed[n:]).decode("ascii", "replace").replace("\r", "")

    @property
    def seconds(self) -> float:
        return self.m.seconds

    @property
    def cycles(self) -> float:
        return self.m.cpu.cycles / 2

    def state(self) -> dict:
        sync(self.m, self.gpi)
        return self.plant.state()

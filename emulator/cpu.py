"""The Series 16 processor: the ``CPU`` object around the core in ``emulator/core.py``.

The core (registers in closure cells, pre-decoded handlers, cycle counting in
half-cycles) is built once per CPU by ``core.build``; this class gives the monitor,
the devices and the tests registers as attributes, running, stepping and the
console actions.
"""
from __future__ import annotations

from . import isa
from .core import build as _build


class CPUConfig:
    """What varies between machines; see isa.MODELS and docs/emulator.md."""

    def __init__(self, model: isa.Model, illegal: str = "stop", idle_skip: bool = True,
                 protect_keyin: bool | None = None, blocks: bool = True):
        self.model = model
        self.illegal = illegal              # "stop" (default) or "nop"
        self.idle_skip = idle_skip
        self.blocks = blocks                # translate runs of instructions (blocks.py)
        self.protect_keyin = model.protect_keyin if protect_keyin is None else protect_keyin


def _register(name: str, settable: bool = True) -> property:
    """The core's register ``name`` as an attribute of the CPU."""
    def get(self):
        return self._core["get"](name)

    def put(self, value):
        self._core["put"](name, value)
    return property(get, put if settable else None)


class CPU:
    """Registers and control of one processor.  Memory is a plain list of words."""

    REGISTERS = ("A", "B", "X", "P", "C", "SC", "MASK", "PI")

    def __init__(self, cfg: CPUConfig, memory: list[int], bus, clock):
        self.cfg = cfg
        self.model = cfg.model
        self.memory = memory
        self.bus = bus
        self.clock = clock
        self._icount = [0]
        self._core = _build(cfg, memory, bus, clock, bus.devtab, self._icount)
        self._core["master_clear"]()
        bus.cpu = self

    # registers as attributes, for the monitor and tests (properties: a plain
    # attribute look-up, not a failed one and then __getattr__)
    a, b, x, p, c, sc, mask, pi = (_register(r) for r in REGISTERS)
    ext = _register("EXT", settable=False)
    dp = _register("DP", settable=False)

    @property
    def cycles(self) -> int:
        """Machine time in half-cycles."""
        return self._core["get"]("CYC")

    @property
    def instructions(self) -> int:
        return self._icount[0]

    @property
    def waited(self) -> int:
        """Half-cycles the wait-loop skip has jumped over so far: machine time the
        program spent waiting for a device (a host that shows it may rest meanwhile)."""
        return self._core["get"]("WAITED")

    @property
    def halted(self) -> bool:
        return self._core["get"]("HALTED")

    @property
    def stop_reason(self) -> str:
        return self._core["get"]("REASON")

    @property
    def sense(self) -> int:
        return self._core["get"]("SS")

    def set_sense(self, n: int, on: bool) -> None:
        bit = isa.SENSE_SWITCH_BITS[n]
        ss = self._core["get"]("SS")
        self._core["put"]("SS", (ss | bit) if on else (ss & ~bit))

    def set_idle_skip(self, on: bool) -> None:
        self._core["put"]("IDLE_SKIP", on)

    def blocks(self) -> int:
        """How many translated blocks there are (emulator/blocks.py)."""
        return self._core["get"]("BLOCKS")

    def log_interrupts(self, log: list | None) -> None:
        """Append (half-cycle, P) of every interrupt taken to ``log`` (None: stop)."""
        self._core["put"]("ILOG", log)

    def set_protect(self, on: bool) -> None:
        self._core["put"]("PROTECT", on)

    def run(self, limit: int | None = None, breakpoints=(), tracer=None,
            max_instructions: int | None = None) -> str:
        """Run until HLT, stop, breakpoint, or absolute machine time ``limit``."""
        lim = (1 << 62) if limit is None else limit
        return self._core["run"](lim, set(breakpoints), tracer, max_instructions)

    def step(self, n: int = 1, tracer=None) -> str:
        reason = ""
        for _ in range(n):
            reason = self._core["run"](1 << 62, set(), tracer, self._icount[0] + 1)
            if reason not in ("instruction limit", ""):
                break
        return reason

    def master_clear(self) -> None:
        self._core["master_clear"]()

    def request_stop(self, why: str) -> None:
        """Stop at the next instruction boundary (console escape, device trouble)."""
        self._core["request_stop"](why)

    def press_start(self, hold: int = 1000) -> None:
        """The START button while running: a start-button interrupt request held
        for ``hold`` half-cycles (AW's model)."""
        self._core["press_start"](hold)

    def poke(self, address: int, word: int) -> None:
        """A store by a device during a run (a translated block reading the word is
        dropped, emulator/blocks.py)."""
        self._core["poke"](address, word)

    def steal(self, half_cycles: int) -> None:
        """A break cycle taken by a device (RTC increment, DMC transfer)."""
        self._core["steal"](half_cycles)

    def registers(self) -> dict:
        g = self._core["get"]
        return {r: g(r) for r in ("A", "B", "X", "P", "C", "SC", "MASK", "PI")}

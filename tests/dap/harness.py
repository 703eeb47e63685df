"""Test harness for the DAP-16 control program library (dap_src/).

Assembles library files from dap_src/ with the project's assembler, adds a tiny
generated test driver, links them with the project's linker (relocation and
LDR-APM desectorizing, so cross-sector references get links exactly as on the
real load), deposits the words into an emulated DDP-116 and calls one routine:

    s = Session()                                     # library loaded once
    r = s.call("SINX2", a=0o4000)                     # JST SINX2, run to the HLT
    r.a, r.b, r.c, r.cycles                           # registers, exact cost
    r = s.call("INPT", args=["DEC   8"], keys="7.5\\r")  # inline argument words
    r.printed                                         # what the ASR printed

Keys are typed one at a time, each when the program asks for a key (IASR), as an
operator who watches the paper types; ``typeahead=True`` types them all at once.

The driver is::

    CALL CALL  <ENTRY>         (JST through the loader's call block)
         <args>                (inline argument words, source text)
         HLT
         <data cards>          (labels the args may name)

``call`` sets A, B, C (and optionally X = location 0), starts at the CALL,
runs to the HLT within a machine-time limit and checks that the routine
returned right behind its inline arguments.  ``cycles`` is the exact cost of
the call in DDP-116 cycles: the JST, the routine and its return (the driver's
HLT is subtracted), including every teletype wait.

Libraries are linked before the driver (objects in LIBRARY order from '1000),
so the library layout, and with it every routine's cycle count, does not
depend on the driver.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from assembler.assemble import assemble
from assembler.linker import link
from assembler.objtape_read import read_object_tape
from emulator.machine import Machine

REPO = Path(__file__).resolve().parents[2]
DAP_SRC = REPO / "dap_src"
LIBRARY = tuple(p for p in ("lib/arith.dap", "lib/tty.dap") if (DAP_SRC / p).exists())
CYCLE_US = 1.72
HLT_HALF_CYCLES = 3          # fetch (2) + HLT (1): subtracted from every call


class DapError(AssertionError):
    """Assembly, link or run failure, with the diagnostics in the message."""


def card(label: str = "", op: str = "", operand: str = "", comment: str = "") -> str:
    """One fixed-column DAP card: label 1-4, operation 6, operand 12."""
    if len(label) > 4:
        raise ValueError(f"label {label!r} longer than 4 characters")
    line = f"{label:<5}{op:<6}{operand}"
    return (f"{line} {comment}" if comment else line).rstrip()


def _split(line) -> str:
    """A driver line: a tuple (label, op, operand), a raw card starting with a
    blank or '*', or "OP OPERAND" text without a label."""
    if isinstance(line, tuple):
        return card(*line)
    if line[:1] in (" ", "*"):
        return line
    return card("", *line.split(None, 1))


@functools.lru_cache(maxsize=None)
def assemble_file(relpath: str):
    """Assemble one dap_src file (DDP-116 mode); raise with the diagnostics on error."""
    path = DAP_SRC / relpath
    r = assemble([(relpath, path.read_text())], machine="ddp116")
    if not r.ok or r.diagnostics:
        raise DapError(f"{relpath}: " + "; ".join(str(d) for d in r.diagnostics))
    return r


@functools.lru_cache(maxsize=None)
def library_tape(relpath: str):
    """The object tape of one dap_src file, read once (the linker only reads it)."""
    return read_object_tape(assemble_file(relpath).object)


def driver_source(entry: str, args=(), data=()) -> str:
    lines = ["* TEST DRIVER", card("", "REL"), card("CALL", "CALL", entry)]
    lines += [_split(a) for a in args]
    lines += [card("DHLT", "HLT")]
    lines += [_split(d) for d in data]
    lines += [card("", "END")]
    return "\n".join(lines) + "\n"


@dataclass
class Program:
    image: object
    base: int                 # load address of the driver
    symbols: dict             # driver's local symbols -> absolute address
    hlt: int                  # address of the driver's HLT
    call: int                 # address of the JST

    def addr(self, label: str) -> int:
        return self.symbols[label]

    @functools.cached_property
    def own_words(self) -> tuple:
        """(address, word) of the driver and the sector-0 links: what a load puts in
        once the library is in memory (the library's words, tables in sector 0 too,
        keep their state: flags, buffers; the links follow the driver)."""
        links = self.image.links
        return tuple((a, w) for a, w in self.image.words.items()
                     if a >= self.base or a in links)


@functools.lru_cache(maxsize=None)
def build(driver: str, libs: tuple = LIBRARY) -> Program:
    """Assemble the driver, link it behind the libraries."""
    d = assemble([("driver.dap", driver)], machine="ddp116")
    if not d.ok:
        raise DapError("driver: " + "; ".join(str(x) for x in d.diagnostics))
    objs = [library_tape(p) for p in libs] + [d.object]
    img = link(objs, origin=0o1000)
    base = img.subprograms[-1].base
    syms = {name: base + s.value for name, s in d.symbols.items()
            if s.kind == "label" and s.rel and s.defined}
    return Program(img, base, syms, syms["DHLT"], syms["CALL"])


@functools.lru_cache(maxsize=None)
def program(entry: str, args: tuple, data: tuple, libs: tuple) -> Program:
    """The driver calling ``entry`` (``args``, ``data``: driver lines) linked behind
    ``libs``."""
    return build(driver_source(entry, args, data), libs)


@dataclass
class CallResult:
    a: int
    b: int
    x: int
    c: int
    cycles: float             # DDP-116 cycles of JST + routine + return
    half_cycles: int
    printed: str
    reason: str

    @property
    def signed_a(self) -> int:
        return self.a - 0x10000 if self.a & 0x8000 else self.a

    @property
    def microseconds(self) -> float:
        return self.cycles * CYCLE_US


def signed(w: int) -> int:
    w &= 0xFFFF
    return w - 0x10000 if w & 0x8000 else w


class Session:
    """One emulated DDP-116 with the library loaded; drivers are loaded on demand
    behind it (each ``call`` deposits its driver's words)."""

    def __init__(self, libs: tuple = LIBRARY):
        self.libs = tuple(libs)
        self.machine = Machine("ddp116")
        self._loaded_lib = False

    @property
    def asr(self):
        return self.machine.asr

    def load(self, prog: Program) -> None:
        mem = self.machine.memory
        for a, w in prog.own_words if self._loaded_lib else prog.image.words.items():
            mem[a] = w
        self._loaded_lib = True

    def program(self, entry: str, args=(), data=()) -> Program:
        return program(entry, tuple(args), tuple(data), self.libs)

    def call(self, entry: str, a: int = 0, b: int = 0, c: int = 0, x: int | None = None,
             args=(), data=(), keys: str | bytes | None = None, limit_s: float = 1.0,
             memory: dict | None = None, typeahead: bool = False) -> CallResult:
        prog = self.program(entry, args, data)
        self.load(prog)
        m = self.machine
        if memory:
            for addr, words in memory.items():
                addr = prog.addr(addr) if isinstance(addr, str) else addr
                m.deposit(addr, words if isinstance(words, (list, tuple)) else [words])
        if x is not None:
            m.memory[0] = x & 0xFFFF
        cpu = m.cpu
        cpu.a = a & 0xFFFF
        cpu.b = b & 0xFFFF
        cpu.c = c & 1
        cpu.p = prog.call
        printed_before = len(m.asr.printed)
        start = cpu.cycles
        limit = start + int(limit_s / CYCLE_US * 1e6 * 2)
        reason = self._run_typing(prog, keys or "", typeahead, limit)
        half = cpu.cycles - start - HLT_HALF_CYCLES
        printed = bytes(m.asr.printed[printed_before:]).decode("ascii", "replace")
        if reason != "HLT" or cpu.p != prog.hlt + 1:
            raise DapError(f"{entry}: stopped ({reason}) at {cpu.p:06o}, expected HLT at "
                           f"{prog.hlt:06o}; printed {printed!r}")
        return CallResult(cpu.a, cpu.b, m.memory[0], cpu.c, half / 2, half, printed, reason)

    def _run_typing(self, prog: Program, keys, typeahead: bool, limit: int) -> str:
        """Run to ``limit``.  The operator types each key when the program asks for
        one (IASR entered, no key typed and unread), or, with ``typeahead``, all
        at once: keys typed while the program types are printed where they fall."""
        m, cpu = self.machine, self.machine.cpu
        iasr = prog.image.symbols.get("IASR")
        if typeahead or iasr is None:
            if keys:
                m.asr.type(keys)
            return cpu.run(limit)
        keys = [keys[i:i + 1] for i in range(len(keys))]
        while True:
            reason = cpu.run(limit, breakpoints={iasr + 1} if keys else ())
            if not reason.startswith("breakpoint"):
                return reason
            if not m.asr.keys_pending:
                m.asr.type(keys.pop(0))

    def read(self, entry: str, label: str, count: int = 1, args=(), data=()) -> list[int]:
        """Words at a driver label (the driver of ``entry``/``args``/``data``)."""
        prog = self.program(entry, args, data)
        return self.machine.examine(prog.addr(label), count)

    def call_many(self, entry: str, a_values, b_values=None, args=(), data=()):
        """Call ``entry`` once per input; returns (signed A array, cycles array)."""
        import numpy as np
        a_values = list(a_values)
        b_values = [0] * len(a_values) if b_values is None else list(b_values)
        out = np.empty(len(a_values), dtype=np.int64)
        cyc = np.empty(len(a_values), dtype=np.float64)
        for i, (a, b) in enumerate(zip(a_values, b_values)):
            r = self.call(entry, a=int(a), b=int(b), args=args, data=data)
            out[i] = r.signed_a
            cyc[i] = r.cycles
        return out, cyc

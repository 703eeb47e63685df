"""THE Series 16 opcode table: every mnemonic, its word, its class and the machines
that have it.  One table for the DAP-16 assembler, the CPU's decoder (emulator/isa.py
builds its decode maps from it) and the disassembler, so that they cannot disagree.
Pure data and lookups; no machinery of either side (docs/dap16.md, "one table").

Values are the instruction word with F, T, S and address zero (octal).  The machine
sets follow DAP-16 Mod 2's own table, which ends at a configuration-dependent limit:
CF1 (DDP-116) stops before STX, CF4 (DDP-416) before CAS; CF3 (H316) and CF5 (DDP-516)
take the whole table.

Decoding a word (:func:`lookup`) is exact first, then, for the operate (generic A)
group only, with bit 7 ('1000, a don't-care there) flipped: so '141240 is ICR, never
CCA, and '141040 (CRA with bit 7) is still CRA.
"""
from __future__ import annotations

from dataclasses import dataclass

MR = "mr"            # memory reference: [*] address [,1]
SHIFT = "shift"      # count in bits 11-16 (two's complement)
IO = "io"            # 10-bit function/device field
GENERIC = "generic"  # fixed word, no operand
SKIP = "skip"        # fixed word, no operand

DDP116, H316, DDP416, DDP516 = "ddp116", "h316", "ddp416", "ddp516"
MACHINES = (DDP116, H316, DDP416, DDP516)

ALL = frozenset(MACHINES)
NO416 = frozenset({DDP116, H316, DDP516})   # between CAS and the CF1 cut-off
NEW = frozenset({H316, DDP516})             # from STX onward: not on the 116

#: operate group (generic A): F = 3 and opcode 0; its bit 7 is a don't-care
OPERATE_BIT7 = 0o001000

#: mnemonics that assemble to the same word as another one (the other is what a
#: disassembler shows): PZE/*** are a zero word (HLT), DLD/DST/DAD/DSB are LDA/STA/
#: ADD/SUB executed in double-precision mode, SMK is OTA '20.
ALIASES = {"PZE": "HLT", "***": "HLT", "DLD": "LDA", "DST": "STA", "DAD": "ADD",
           "DSB": "SUB", "SMK": "OTA"}


@dataclass(frozen=True)
class Opcode:
    mnemonic: str
    value: int
    cls: str
    machines: frozenset

    @property
    def op6(self) -> int:
        """F,T and 4-bit opcode as DAP lists them (LDX shows its tag: 35)."""
        return (self.value >> 10) & 0o77

    @property
    def op4(self) -> int:
        """The opcode field, bits 3-6 (memory reference and I/O)."""
        return (self.value >> 10) & 0o17


_TABLE = [
    # memory reference
    ("JMP", 0o002000, MR, ALL), ("LDA", 0o004000, MR, ALL), ("ANA", 0o006000, MR, ALL),
    ("STA", 0o010000, MR, ALL), ("ERA", 0o012000, MR, ALL), ("ADD", 0o014000, MR, ALL),
    ("SUB", 0o016000, MR, ALL), ("JST", 0o020000, MR, ALL), ("IRS", 0o024000, MR, ALL),
    ("CAS", 0o022000, MR, NO416), ("IMA", 0o026000, MR, NO416),
    ("MPY", 0o034000, MR, NO416), ("DIV", 0o036000, MR, NO416),
    ("PZE", 0o000000, MR, ALL), ("***", 0o000000, MR, ALL),
    ("STX", 0o032000, MR, NEW), ("LDX", 0o072000, MR, NEW),
    ("DLD", 0o004000, MR, NEW), ("DST", 0o010000, MR, NEW),
    ("DAD", 0o014000, MR, NEW), ("DSB", 0o016000, MR, NEW),
    # input/output
    ("OCP", 0o030000, IO, ALL), ("SKS", 0o070000, IO, ALL), ("INA", 0o130000, IO, ALL),
    ("OTA", 0o170000, IO, ALL), ("SMK", 0o170000, IO, ALL),
    # shifts
    ("LGR", 0o040400, SHIFT, ALL), ("ARS", 0o040500, SHIFT, ALL), ("ARR", 0o040600, SHIFT, ALL),
    ("LGL", 0o041400, SHIFT, ALL), ("ALS", 0o041500, SHIFT, ALL), ("ALR", 0o041600, SHIFT, ALL),
    ("LRL", 0o040000, SHIFT, NO416), ("LRS", 0o040100, SHIFT, NO416),
    ("LRR", 0o040200, SHIFT, NO416), ("LLL", 0o041000, SHIFT, NO416),
    ("LLS", 0o041100, SHIFT, NO416), ("LLR", 0o041200, SHIFT, NO416),
    # generic
    ("HLT", 0o000000, GENERIC, ALL), ("ENB", 0o000401, GENERIC, ALL),
    ("INH", 0o001001, GENERIC, ALL), ("RMP", 0o000021, GENERIC, ALL),
    ("ERM", 0o001401, GENERIC, ALL), ("CRA", 0o140040, GENERIC, ALL),
    ("SCA", 0o000041, GENERIC, NO416), ("NRM", 0o000101, GENERIC, NO416),
    ("IAB", 0o000201, GENERIC, NO416), ("DXA", 0o000011, GENERIC, NO416),
    ("EXA", 0o000013, GENERIC, NO416), ("SSP", 0o140100, GENERIC, NO416),
    ("SSM", 0o140500, GENERIC, NO416), ("CHS", 0o140024, GENERIC, NO416),
    ("RCB", 0o140200, GENERIC, NO416), ("CCA", 0o140240, GENERIC, NO416),
    ("CSA", 0o140320, GENERIC, NO416), ("CMA", 0o140401, GENERIC, NO416),
    ("TCA", 0o140407, GENERIC, NO416), ("SCB", 0o140600, GENERIC, NO416),
    ("ACA", 0o141216, GENERIC, NO416), ("AOA", 0o141206, GENERIC, NO416),
    ("CAR", 0o141044, GENERIC, NEW), ("CAL", 0o141050, GENERIC, NEW),
    ("ICL", 0o141140, GENERIC, NEW), ("ICR", 0o141240, GENERIC, NEW),
    ("ICA", 0o141340, GENERIC, NEW), ("DBL", 0o000007, GENERIC, NEW),
    ("SGL", 0o000005, GENERIC, NEW), ("INK", 0o000043, GENERIC, NEW),
    ("OTK", 0o171020, GENERIC, NEW),
    # skips
    ("SKP", 0o100000, SKIP, ALL), ("SZE", 0o100040, SKIP, ALL), ("SPL", 0o100400, SKIP, ALL),
    ("NOP", 0o101000, SKIP, ALL), ("SNZ", 0o101040, SKIP, ALL), ("SMI", 0o101400, SKIP, ALL),
    ("SPS", 0o101200, SKIP, ALL), ("SPN", 0o100200, SKIP, ALL),
    ("SRC", 0o100001, SKIP, NO416), ("SSC", 0o101001, SKIP, NO416),
    ("SR4", 0o100002, SKIP, NO416), ("SS4", 0o101002, SKIP, NO416),
    ("SR3", 0o100004, SKIP, NO416), ("SS3", 0o101004, SKIP, NO416),
    ("SR2", 0o100010, SKIP, NO416), ("SS2", 0o101010, SKIP, NO416),
    ("SR1", 0o100020, SKIP, NO416), ("SS1", 0o101020, SKIP, NO416),
    ("SSR", 0o100036, SKIP, NO416), ("SSS", 0o101036, SKIP, NO416),
    ("SLZ", 0o100100, SKIP, NO416), ("SLN", 0o101100, SKIP, NO416),
]


OPCODES: dict[str, Opcode] = {m: Opcode(m, v, c, ms) for m, v, c, ms in _TABLE}

#: fixed words (generic and skip) -> the opcode a disassembler names them by
FIXED: dict[int, Opcode] = {}
for _op in OPCODES.values():
    if _op.cls in (GENERIC, SKIP) and _op.mnemonic not in ALIASES:
        FIXED.setdefault(_op.value, _op)

#: memory-reference opcode field -> opcode (STX for field '15; LDX is STX with tag)
MR_FIELDS: dict[int, Opcode] = {op.op4: op for op in OPCODES.values()
                                if op.cls == MR and op.mnemonic not in ALIASES
                                and op.mnemonic != "LDX"}
#: the four I/O instructions by bits 1-6 with the rest zero
IO_OPS: dict[int, Opcode] = {op.value: op for op in OPCODES.values()
                             if op.cls == IO and op.mnemonic not in ALIASES}
#: shift function (bits 7-10) -> opcode
SHIFT_FUNCTIONS: dict[int, Opcode] = {(op.value >> 6) & 0o17: op
                                      for op in OPCODES.values() if op.cls == SHIFT}


def is_operate(word: int) -> bool:
    return (word & 0o176000) == 0o140000


def lookup(word: int) -> Opcode | None:
    """The generic or skip instruction a fixed word is: exact, or for the operate
    group with bit 7 flipped; None for any other word (or no such instruction)."""
    op = FIXED.get(word)
    if op is None and is_operate(word):
        op = FIXED.get(word ^ OPERATE_BIT7)
    return op


def available(op: Opcode, machine: str) -> bool:
    return machine in op.machines


def shift_count(word: int) -> int:
    """Shift counts are stored as 64 - n in bits 11-16 (0 = no shift)."""
    return (64 - (word & 0o77)) & 0o77

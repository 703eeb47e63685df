"""Series 16 instruction set as tables: formats, mnemonics, cycle costs, machine models.

Sources: ../shared/research/series16-isa.md (sections 3-12, timing 11.2/11.4).  Costs
are in half-cycles and *exclude* the fetch (2 half-cycles, charged for every
instruction) and indirect levels (2 each); they are the AW emulator's model, which
matches the DDP-116 figures of the 1967 report (ADD 3.4 us, MPY 9.5 us, DIV ~17 us).
Every cost the CPU charges comes from here (emulator/core.py, tools/gen_core.py).
"""
from __future__ import annotations

from dataclasses import dataclass

from emulator import opcodes as OPS

FETCH = 2          # half-cycles for the instruction fetch
INDIRECT = 2       # half-cycles per indirect level
INTERRUPT = 6      # forced JST* '63, no fetch (3 cycles), its indirect level included
OPERATE_EXTRA = 0  # generic A (operate) codes: the fetch cycle only
TWO_PASS = 1       # TCA and the 516 gate codes that pass the adder twice: half a cycle more
SKIP_EXTRA = 0     # skips: the fetch cycle only
SHIFT_EXTRA = 0    # shifts: the fetch cycle ...
SHIFT_PER_PLACE = 1  # ... and half a cycle per place
NRM_PER_PLACE = 1  # NRM: half a cycle per normalising shift

# Mnemonics and words come from the one Series 16 opcode table (emulator/opcodes.py),
# which the assembler and the disassembler use too; the costs are here.

# --- memory-reference instructions: extra half-cycles by mnemonic ---------------------
MR_EXTRA = {
    "JMP": 0, "LDA": 2, "ANA": 2, "STA": 2, "ERA": 2, "ADD": 2, "SUB": 2, "JST": 4,
    "CAS": 4, "IRS": 4, "IMA": 4,
    "STX": 2,   # opcode field '15, tag bit 0; with tag 1 the same field is LDX
    "MPY": 9,
    "DIV": 19,  # 316/516, +1 with a second correction step (divide.py); see Model
}
#: opcode field (bits 3-6) -> (mnemonic, extra)
MR = {field: (op.mnemonic, MR_EXTRA[op.mnemonic]) for field, op in OPS.MR_FIELDS.items()}
LDX_EXTRA = 4
DP_EXTRA = 2       # double-precision LDA/STA/ADD/SUB: one more cycle

# --- generic type B (control), exact codes -> (mnemonic, extra) -----------------------
GENERIC_B_EXTRA = {"HLT": 1}            # NRM: plus one half-cycle per normalising shift
GENERIC_B = {w: (op.mnemonic, GENERIC_B_EXTRA.get(op.mnemonic, 0))
             for w, op in OPS.FIXED.items() if op.cls == OPS.GENERIC and w >> 14 == 0}
# AW: these undefined generic-B codes also halt (the O16-11T1 loader ends with '000012)
HLT_ALIASES = (0o000002, 0o000012)

# --- generic type A (operate), canonical codes; bit 7 ('1000) is a don't-care ---------
GENERIC_A = {w: op.mnemonic for w, op in OPS.FIXED.items()
             if op.cls == OPS.GENERIC and OPS.is_operate(w)}

# --- shifts: bits 7-10 (word >> 6 & 0o17) -> (mnemonic, long, rotate, arithmetic, left)
SHIFT_KINDS = {   # mnemonic -> (long, rotate, arithmetic, left)
    "LRL": (True, False, False, False), "LRS": (True, False, True, False),
    "LRR": (True, True, False, False), "LGR": (False, False, False, False),
    "ARS": (False, False, True, False), "ARR": (False, True, False, False),
    "LLL": (True, False, False, True), "LLS": (True, False, True, True),
    "LLR": (True, True, False, True), "LGL": (False, False, False, True),
    "ALS": (False, False, True, True), "ALR": (False, True, False, True),
}
SHIFTS = {fn: (op.mnemonic, *SHIFT_KINDS[op.mnemonic])
          for fn, op in OPS.SHIFT_FUNCTIONS.items()}
# the four "arithmetic rotate" codes (516 behaviours, AB16-CMT5 executes one); DAP has
# no mnemonic for them
SHIFTS.update({
    0o03: ("LRS/OR", True, True, True, False),
    0o07: ("ARS/OR", False, True, True, False),
    0o13: ("LLS/R", True, True, True, True),
    0o17: ("ALS/R", False, True, True, True),
})

# --- skips: bits 8-16 select tests ('400 A minus, '200 parity error, '100 A odd, '040 A
# nonzero, '020-'002 SS1-SS4, '001 C set), bit 7 ('1000) reverses ------------------------
SENSE_SWITCH_BITS = {1: 0o20, 2: 0o10, 3: 0o04, 4: 0o02}

IO_OPS = {w: op.mnemonic for w, op in OPS.IO_OPS.items()}
IO_EXTRA = 2       # OCP SKS INA OTA SMK OTK: two cycles

# Mnemonics the DDP-116 lacked (DAP-16 Mod 2 CF1 table cut-off, note section 12.2).
NOT_ON_116 = frozenset(op.mnemonic for op in OPS.OPCODES.values()
                       if OPS.DDP116 not in op.machines)


@dataclass(frozen=True)
class Model:
    name: str
    cycle_us: float
    memory_words: int = 8192
    has_hsa: bool = True            # MPY, DIV, NRM, SCA (high-speed arithmetic option)
    has_ext: bool = False           # EXA/DXA extended addressing
    full_516: bool = False          # LDX/STX, byte ops, DP mode, INK/OTK, gate-model group A
    protect_keyin: bool = False     # stores to '1-'17 ignored
    div_extra: int = 19             # DIV beyond the fetch; +1 for a second correction
    has_rtc: bool = False


MODELS = {
    # Case's DDP-116: 1.72 us cycle, 8K, HSA installed; DIV about 17 us -> 10 cycles
    # (10.5 with a second correction step; docs/emulator.md).
    "ddp116": Model("ddp116", 1.72, 8192, has_hsa=True, has_ext=False, full_516=False,
                    protect_keyin=False, div_extra=18, has_rtc=False),
    "h316": Model("h316", 1.60, 32768, has_hsa=True, has_ext=True, full_516=True,
                  protect_keyin=True, has_rtc=True),
    "ddp516": Model("ddp516", 0.96, 32768, has_hsa=True, has_ext=True, full_516=True,
                    protect_keyin=True, has_rtc=True),
}

MEMORY_SIZES = (4096, 8192, 16384, 32768)


def shift_count(word: int) -> int:
    """Shift counts are stored as 64 - n in bits 11-16 (0 = no shift)."""
    return OPS.shift_count(word)


def mnemonic(word: int) -> str:
    """A short disassembly, for traces, the monitor and error messages."""
    from .disasm import instruction
    return instruction(word)

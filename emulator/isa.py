"""Series 16 instruction set as tables: formats, mnemonics, cycle costs, machine models.

Sources: ../shared/research/series16-isa.md (sections 3-12, timing 11.2/11.4).  Costs
are in half-cycles and *exclude* the fetch (2 half-cycles, charged for every
instruction) and indirect levels (2 each); they are the AW emulator's model, which
matches the DDP-116 figures of the 1967 report (ADD 3.4 us, MPY 9.5 us, DIV ~17 us).
Every cost the CPU charges comes from here (emulator/core.py, tools/gen_core.py).
"""
from __future__ import annotations

from dataclasses import dataclass

FETCH = 2          # half-cycles for the instruction fetch
INDIRECT = 2       # half-cycles per indirect level
INTERRUPT = 6      # forced JST* '63, no fetch (3 cycles), its indirect level included
OPERATE_EXTRA = 0  # generic A (operate) codes: the fetch cycle only
TWO_PASS = 1       # TCA and the 516 gate codes that pass the adder twice: half a cycle more
SKIP_EXTRA = 0     # skips: the fetch cycle only
SHIFT_EXTRA = 0    # shifts: the fetch cycle ...
SHIFT_PER_PLACE = 1  # ... and half a cycle per place
NRM_PER_PLACE = 1  # NRM: half a cycle per normalising shift

# --- memory-reference instructions: opcode field (bits 3-6) -> (mnemonic, extra) -----
MR = {
    0o01: ("JMP", 0),
    0o02: ("LDA", 2),
    0o03: ("ANA", 2),
    0o04: ("STA", 2),
    0o05: ("ERA", 2),
    0o06: ("ADD", 2),
    0o07: ("SUB", 2),
    0o10: ("JST", 4),
    0o11: ("CAS", 4),
    0o12: ("IRS", 4),
    0o13: ("IMA", 4),
    0o15: ("STX", 2),   # tag bit 0; with tag 1 the same field is LDX
    0o16: ("MPY", 9),
    0o17: ("DIV", 19),  # 316/516, +1 with a second correction step (divide.py); see Model
}
LDX_EXTRA = 4
DP_EXTRA = 2       # double-precision LDA/STA/ADD/SUB: one more cycle

# --- generic type B (control), exact codes --------------------------------------------
GENERIC_B = {
    0o000000: ("HLT", 1),
    0o000005: ("SGL", 0),
    0o000007: ("DBL", 0),
    0o000011: ("DXA", 0),
    0o000013: ("EXA", 0),
    0o000021: ("RMP", 0),
    0o000041: ("SCA", 0),
    0o000043: ("INK", 0),
    0o000101: ("NRM", 0),   # plus one half-cycle per normalising shift
    0o000201: ("IAB", 0),
    0o000401: ("ENB", 0),
    0o001001: ("INH", 0),
    0o001401: ("ERM", 0),
}
# AW: these undefined generic-B codes also halt (the O16-11T1 loader ends with '000012)
HLT_ALIASES = (0o000002, 0o000012)

# --- generic type A (operate), canonical codes; bit 7 ('1000) is a don't-care ---------
GENERIC_A = {
    0o140024: "CHS", 0o140040: "CRA", 0o140100: "SSP", 0o140200: "RCB",
    0o140240: "CCA", 0o140320: "CSA", 0o140401: "CMA", 0o140407: "TCA",
    0o140500: "SSM", 0o140600: "SCB", 0o141044: "CAR", 0o141050: "CAL",
    0o141140: "ICL", 0o141206: "AOA", 0o141216: "ACA", 0o141240: "ICR",
    0o141340: "ICA",
}

# --- shifts: bits 7-10 (word >> 6 & 0o17) -> (mnemonic, long, rotate, arithmetic, left)
SHIFTS = {
    0o00: ("LRL", True, False, False, False),
    0o01: ("LRS", True, False, True, False),
    0o02: ("LRR", True, True, False, False),
    0o04: ("LGR", False, False, False, False),
    0o05: ("ARS", False, False, True, False),
    0o06: ("ARR", False, True, False, False),
    0o10: ("LLL", True, False, False, True),
    0o11: ("LLS", True, False, True, True),
    0o12: ("LLR", True, True, False, True),
    0o14: ("LGL", False, False, False, True),
    0o15: ("ALS", False, False, True, True),
    0o16: ("ALR", False, True, False, True),
    # the four "arithmetic rotate" codes (516 behaviours, AB16-CMT5 executes one)
    0o03: ("LRS/OR", True, True, True, False),
    0o07: ("ARS/OR", False, True, True, False),
    0o13: ("LLS/R", True, True, True, True),
    0o17: ("ALS/R", False, True, True, True),
}

# --- skips: bits 8-16 select tests ('400 A minus, '200 parity error, '100 A odd, '040 A
# nonzero, '020-'002 SS1-SS4, '001 C set), bit 7 ('1000) reverses ------------------------
SENSE_SWITCH_BITS = {1: 0o20, 2: 0o10, 3: 0o04, 4: 0o02}

IO_OPS = {0o030000: "OCP", 0o070000: "SKS", 0o130000: "INA", 0o170000: "OTA"}
IO_EXTRA = 2       # OCP SKS INA OTA SMK OTK: two cycles

# Mnemonics the DDP-116 lacked (DAP-16 Mod 2 CF1 table cut-off, note section 12.2).
NOT_ON_116 = frozenset({"STX", "LDX", "CAR", "CAL", "ICL", "ICR", "ICA",
                        "DBL", "SGL", "INK", "OTK"})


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
    return (64 - (word & 0o77)) & 0o77


def mnemonic(word: int) -> str:
    """A short disassembly, for traces, the monitor and error messages."""
    w = word & 0xFFFF
    op = (w >> 10) & 0o17
    ft = w >> 14
    if op == 0:
        if ft == 0:
            if w in GENERIC_B:
                return GENERIC_B[w][0]
            return "HLT?" if w in HLT_ALIASES else f"OCT {w:06o}"
        if ft == 1:
            name = SHIFTS[(w >> 6) & 0o17][0]
            return f"{name} {shift_count(w)}"
        if ft == 2:
            return "SKIP " + f"{w:06o}"
        return GENERIC_A.get(w & ~0o1000, GENERIC_A.get(w, f"OPR {w:06o}"))
    if op == 0o14:
        kind = IO_OPS[(w & 0o140000) | 0o030000]
        return f"{kind} '{(w >> 6) & 0o17:02o}{w & 0o77:02o}"
    if op == 0o15:
        name = "LDX" if ft & 1 else "STX"
        return f"{name}{'*' if ft & 2 else ''} '{w & 0o1777:o}"
    name = MR[op][0]
    return (f"{name}{'*' if w & 0o100000 else ''} "
            f"{'C' if w & 0o1000 else ''}'{w & 0o777:o}{',1' if w & 0o40000 else ''}")

"""The disassembler: a memory word as the DAP-16 statement that assembles to it.

Names come from the one Series 16 opcode table (emulator/opcodes.py) that the assembler
assembles with and the CPU decodes with, looked up the same way (exact word first, then
for the operate group with the don't-care bit 7 flipped).  With the word's address the
memory-reference target is absolute (the sector bit resolved), so the text assembles
back to the same word at that address; a word no mnemonic makes is ``OCT``.
"""
from __future__ import annotations

from emulator import opcodes as OPS

MR_FIELD_IO = 0o14
MR_FIELD_X = 0o15


def _octal_constant(w: int) -> str:
    return f"OCT {w:06o}"


def _fixed(w: int) -> str | None:
    op = OPS.lookup(w)
    return op.mnemonic if op is not None else None


def target(word: int, address: int) -> int:
    """The memory-reference address of ``word`` at ``address``: its 9 bits, in sector
    0 or (sector bit set) in the instruction's own sector."""
    base = address & 0o77000 if word & 0o1000 else 0
    return base | (word & 0o777)


def instruction(word: int, address: int | None = None) -> str:
    """``LDA* '1234,1``, ``LGR 8``, ``OCP '0104``, ``SNZ``, ``OCT 101060``..."""
    w = word & 0xFFFF
    field = (w >> 10) & 0o17
    ft = w >> 14
    if field == 0:
        if ft == 1:                               # shift
            op = OPS.SHIFT_FUNCTIONS.get((w >> 6) & 0o17)
            return f"{op.mnemonic} {OPS.shift_count(w)}" if op else _octal_constant(w)
        return _fixed(w) or _octal_constant(w)   # generic, skip, operate
    if field == MR_FIELD_IO:
        fixed = OPS.FIXED.get(w)                  # OTK is a whole word
        if fixed is not None:
            return fixed.mnemonic
        op = OPS.IO_OPS[(w & 0o140000) | 0o030000]
        return f"{op.mnemonic} '{w & 0o1777:04o}"
    indirect = "*" if w & 0o100000 else ""
    if field == MR_FIELD_X:                       # the tag bit is part of the opcode
        name, indexed = ("LDX" if w & 0o40000 else "STX"), ""
    else:
        name, indexed = OPS.MR_FIELDS[field].mnemonic, (",1" if w & 0o40000 else "")
    if address is None:
        where = f"{'C' if w & 0o1000 else ''}'{w & 0o777:o}"
    else:
        where = f"'{target(w, address):o}"
    return f"{name}{indirect} {where}{indexed}"


def listing(memory, lo: int, hi: int, symbols=None, machine: str | None = None) -> list[str]:
    """Lines ``'ADDRESS  WORD  LABEL  STATEMENT  ; TARGET`` from lo to hi inclusive;
    ``symbols`` (emulator.symbols.Symbols) names addresses and targets, ``machine``
    marks instructions that machine lacks."""
    lines = []
    for a in range(lo, hi + 1):
        w = memory[a] & 0xFFFF
        text = instruction(w, a)
        label = symbols.by_address.get(a, "") if symbols else ""
        notes = []
        field = (w >> 10) & 0o17
        if symbols and field not in (0, MR_FIELD_IO):
            name = symbols.describe(target(w, a))
            if name:
                notes.append(name)
        op = OPS.OPCODES.get(text.split()[0].rstrip("*"))
        if machine and op is not None and machine in OPS.MACHINES and \
                not OPS.available(op, machine):
            notes.append(f"not on the {machine}")
        line = f"'{a:06o}  {w:06o}  {label:<6} {text:<18}"
        lines.append((line + ("  ; " + ", ".join(notes) if notes else "")).rstrip())
    return lines

"""Block translation: a straight run of instructions into one generated Python function.

Why: the interpreter in ``emulator/core.py`` pays a table look-up, a call and the
loop's bookkeeping for every instruction; a run of instructions translated once into
one function pays them once per run.  Every address, sector bit, cost and operand
mode of the run is a constant there, so a 32K machine's bank logic or an indexed
address is a line of arithmetic instead of a call.

The promise is the interpreter's, exactly (tests/emulator/test_blocks.py checks it):
the same half-cycles, memory, registers, instruction count and interrupt instants.
A block runs only if its last instruction starts before ``stop`` (the next event or
the run's limit), so an event still falls on the instruction boundary it would
have.  An instruction a block does not translate (I/O, HLT, ENB, DIV, DST, a
counted delay loop or JMP * that core.py skips as a whole) is its last, run by the
interpreter's handler for that word; a pointer with a further indirect or index
flag leaves the block before its instruction, a store into translated code after
it, and the interpreter takes over there.

This module only writes the source (``translate``); core.py owns the block table,
compiles the source in the closure of the register cells, and invalidates a block
when a word it was made from is written.
"""
from __future__ import annotations

from . import isa as ISA

MAX_LEN = 48              # instructions per block at most

# bodies of the memory-reference instructions that neither branch nor skip, in terms
# of ``ea`` (the effective address) and the register names of core.build; a store
# is "STORE v" (the translator writes it, and leaves the block if it hit code)
MR_PLAIN = {
    "LDA": "A = M[ea]",
    "ANA": "A &= M[ea]",
    "ERA": "A ^= M[ea]",
    "ADD": "m = M[ea]\nr = A + m\nC = (((A ^ r) & (m ^ r)) >> 15) & 1\nA = r & 0xFFFF",
    "SUB": "m = M[ea]\nr = A - m\nC = (((A ^ m) & (A ^ r)) >> 15) & 1\nA = r & 0xFFFF",
    "STA": "STORE A",
    "IMA": "v = M[ea]\nSTORE A\nA = v",
    "STX": "STORE M[0]",
    "MPY": "a = A - ((A & 0x8000) << 1)\nm = M[ea]\nm -= (m & 0x8000) << 1\n"
           "p = a * m\nA = (p >> 15) & 0xFFFF\nB = p & 0x7FFF\nSC = (B << 2) & 0o74",
    # double-precision mode (DBL): LDA ADD SUB are these (DST, two stores, is not here)
    "DLD": "SC = A & 0o77\nA = M[ea & ~1]\nB = M[ea | 1]",
    "DAD": "dpadd(ea, 1)",
    "DSB": "dpadd(ea, -1)",
}

# operate (generic A) and the simple generic B codes, by mnemonic; core.py's handlers
# of the same names do the same (tests/emulator/test_blocks.py runs every one both ways)
SIMPLE = {
    "CHS": "A ^= 0x8000", "CRA": "A = 0", "SSP": "A &= 0x7FFF", "RCB": "C = 0",
    "CCA": "A = 0\nC = 0", "CSA": "C = A >> 15\nA &= 0x7FFF", "CMA": "A ^= 0xFFFF",
    "TCA": "A = (-A) & 0xFFFF", "SSM": "A |= 0x8000", "SCB": "C = 1",
    "CAR": "A &= 0o177400", "CAL": "A &= 0o377", "ICL": "A >>= 8",
    "AOA": "C = 1 if A == 0x7FFF else 0\nA = (A + 1) & 0xFFFF",
    "ACA": "c = C\nC = 1 if (A == 0x7FFF and c) else 0\nA = (A + c) & 0xFFFF",
    "ICR": "A = (A << 8) & 0xFF00", "ICA": "A = ((A << 8) | (A >> 8)) & 0xFFFF",
    "IAB": "SC = B & 0o77\nA, B = B, A", "SCA": "A = SC & 0o77",
    "NOP": "",
}
# the registers a block may assign (declared nonlocal in every block)
REGISTERS = ("A", "B", "C", "SC", "P", "cyc")
# every name of core.build a block may read (the closure it is given)
FREE = REGISTERS + ("M", "CF", "ic", "T", "stop", "inval", "write_low", "step1",
                    "BE", "EP", "stale", "SS", "decode_into", "dpadd")


class Machine:
    """What the translation of a word depends on besides the word and its address:
    the memory size and the addressing mode (extended or not); ``base`` numbers the
    blocks of this mode apart from the other's (core.build)."""

    def __init__(self, pmask: int, big: bool, ext: bool, dp: bool, base: int):
        self.pmask = pmask
        self.big = big and not ext          # the bank bit comes from P
        self.ext = ext
        self.dp = dp                        # double precision: LDA is DLD... (decoded so)
        self.base = base


def in_block_range(a: int) -> bool:
    """Addresses a block may cover: not the 16 low words of a bank (X, the key-in
    loader), whose stores core.write_low handles, so a store there never hits a block."""
    return bool(a & 0o37760)


class _Writer:
    """Source lines of one block, with the running cost and instruction count."""

    def __init__(self, start):
        self.start = start
        self.lines = []
        self.acc = 0          # half-cycles from the block's start to this instruction
        self.n = 0            # instructions before this one

    def emit(self, text, indent=2):
        for ln in text.split("\n"):
            if ln:
                self.lines.append("    " * indent + ln)

    def leave(self, p_expr, acc, n, indent):
        """Leave the block with P = p_expr after ``n`` instructions costing ``acc``."""
        self.emit(f"P = {p_expr}\ncyc += {acc}\nic[0] += {n}\nreturn", indent)

    def leave_before(self, a, indent):
        """Leave before the instruction at ``a`` (the interpreter runs it)."""
        if self.n == 0:
            self.emit(f"P = {a}\nreturn step1()", indent)
        else:
            self.leave(a, self.acc, self.n, indent)


def _ea_source(w, a, mach, out):
    """Effective address of the memory-reference word ``w`` at ``a`` (the rules of
    core.EA with P - 1 = a), as source setting ``ea``; returns the indirect
    half-cycles.  A pointer with a further flag leaves the block."""
    y = _direct_ea(w, a, mach)
    pm = mach.pmask
    if mach.ext:                               # indirect first, then the index (post)
        if w & 0x8000:
            out.emit(f"iw = M[{y}]\nif iw & 0x8000:")
            out.leave_before(a, 3)
            ea = "(iw + M[0]) & 0o77777" if w & 0x4000 else "iw"
            out.emit(f"ea = ({ea}) & {pm}")
            return ISA.INDIRECT
        out.emit(f"ea = ((M[0] + {y}) & 0o77777) & {pm}" if w & 0x4000 else f"ea = {y}")
        return 0
    bank = y & 0o40000
    if w & 0x4000:
        yx = f"({bank} | (({y} + M[0]) & 0o37777))"
    else:
        yx = None
    if not w & 0x8000:
        out.emit(f"ea = {yx} & {pm}" if yx else f"ea = {y & pm}")
        return 0
    # one level through a plain pointer; a pointer with a flag: the interpreter
    out.emit(f"iw = M[{yx} & {pm}]" if yx else f"iw = M[{y & pm}]")
    out.emit("if iw & 0xC000:")
    out.leave_before(a, 3)
    if yx:
        out.emit(f"ea = ({yx} & 0o40000 | (iw & 0o37777)) & {pm}")
    else:
        out.emit(f"ea = ({bank} | (iw & 0o37777)) & {pm}")
    return ISA.INDIRECT


def _store(value, const_ea, out):
    """A store of ``value`` at ``ea``; returns the source to run after the rest of the
    instruction if it wrote a translated word (None for a low address, never one)."""
    if const_ea is not None and not in_block_range(const_ea):
        out.emit(f"write_low(ea, {value})")
        return None
    if const_ea is None:
        out.emit(f"if ea & 0o37760:\n    M[ea] = {value}\nelse:\n    write_low(ea, {value})")
    else:
        out.emit(f"M[ea] = {value}")
    return "CF[ea]"


def _mr(kind, w, a, mach, out, words):
    """One memory-reference instruction; returns 'end' if it ends the block, 'loop' if
    it jumps back to the block's start, the address it jumps forward to, None to go
    on, False if not translatable."""
    name, extra = kind[1], kind[2]
    if name == "LDX":
        w &= ~0x4000                    # the tag bit is part of LDX's opcode
    cost = ISA.FETCH + extra
    pn = (a + 1) & mach.pmask
    const = None if w & 0xC000 else _direct_ea(w, a, mach)
    if name == "JMP":
        if const is not None:
            if const == a:
                return False                   # JMP *: the interpreter's idle skip
            out.acc += cost; out.n += 1
            if const == out.start:
                return "loop"
            if a < const and const in words:     # a jump forward: the block goes on there
                return const
            out.leave(const, out.acc, out.n, 2)
            return "end"
        n = _ea_source(w, a, mach, out)
        out.emit(f"if ea == {a}:")            # a jump to itself: the idle skip
        out.leave_before(a, 3)
        out.leave("ea", out.acc + cost + n, out.n + 1, 2)
        return "end"
    if name == "IRS" and const is not None and pn in words:
        w2 = words[pn]
        if w2 & 0o176000 == 0o002000 and _direct_ea(w2, pn, mach) == a:
            return False                       # IRS / JMP *-1: core.count_loop's
    n = _ea_source(w, a, mach, out)
    total = out.acc + cost + n
    if name in MR_PLAIN:
        hit = None
        for ln in MR_PLAIN[name].split("\n"):
            if ln.startswith("STORE "):
                hit = _store(ln[6:], const, out)
            else:
                out.emit(ln)
        if hit:
            out.emit(f"if {hit}:\n    inval(ea)")
            out.leave(pn, total, out.n + 1, 3)
        out.acc = total; out.n += 1
        return None
    if name == "LDX":
        out.emit("v = M[ea]\nM[0] = v")
        if mach.big and a & 0o40000:
            out.emit("M[0o40000] = v")      # X of the upper bank (core.write_low)
        out.acc = total; out.n += 1
        return None
    if name == "JST":
        keep = 0o100000 if mach.ext else 0o140000      # core's jkeep
        hit = _store(f"(M[ea] & {keep}) | {pn & ~keep & 0xFFFF}", const, out)
        if hit:
            out.emit(f"if {hit}:\n    inval(ea)")
        out.leave(f"(ea + 1) & {mach.pmask}", total, out.n + 1, 2)
        return "end"
    if name == "CAS":
        out.emit("a = A ^ 0x8000\nm = M[ea] ^ 0x8000\nif a == m:")
        out.leave((pn + 1) & mach.pmask, total, out.n + 1, 3)
        out.emit("if a < m:")
        out.leave((pn + 2) & mach.pmask, total, out.n + 1, 3)
        out.acc = total; out.n += 1
        return None
    if name == "IRS":
        out.emit("v = (M[ea] + 1) & 0xFFFF")
        hit = _store("v", const, out)
        if hit:
            out.emit(f"if {hit}:\n    inval(ea)")
            out.leave(f"{pn} if v else {(pn + 1) & mach.pmask}", total, out.n + 1, 3)
        out.emit("if not v:")
        out.leave((pn + 1) & mach.pmask, total, out.n + 1, 3)
        out.acc = total; out.n += 1
        return None
    return False


def _direct_ea(w, a, mach):
    """The address of a direct, unindexed memory-reference word at ``a``."""
    y = w & 0o777
    if w & 0o1000:
        y |= a & 0o77000
    if mach.big:
        y |= a & 0o40000
    return y & mach.pmask


def _skip(w, a, mach, out):
    bits = w & 0o777
    terms = []
    if bits & 0o400:
        terms.append("A & 0x8000")
    if bits & 0o100:
        terms.append("A & 1")
    if bits & 0o040:
        terms.append("A")
    if bits & 0o036:
        terms.append(f"SS & {bits & 0o036}")
    if bits & 0o001:
        terms.append("C")
    cond = " or ".join(f"({t})" for t in terms) or "False"
    test = cond if w & 0o1000 else f"not ({cond})"
    cost = ISA.FETCH + ISA.SKIP_EXTRA
    out.emit(f"if {test}:")
    out.leave((a + 2) & mach.pmask, out.acc + cost, out.n + 1, 3)
    out.acc += cost; out.n += 1


def _tail(w, a, mach, out):
    """The block's last instruction, one it does not translate (I/O, HLT, DIV, a
    loop core.py skips...): its interpreter handler, called where the interpreter
    would call it (P past it, the time at its start); whatever it does to P, the
    time, the tables or ``stop`` takes effect after the block."""
    out.emit(f"cyc += {out.acc}\nic[0] += {out.n + 1}\nP = {(a + 1) & mach.pmask}\n"
             f"cyc += (T[{w}] or decode_into({w}))()\nreturn")
    out.n += 1
    return "tail"


def translate(start, words, classify, mach):
    """Source of the block starting at ``start`` (``words``: address -> word, enough
    of memory from ``start`` on; ``classify(w)`` says what the interpreter makes of a
    word, see core.build) and the addresses it covers (start, end); None if fewer
    than two instructions can be translated."""
    out = _Writer(start)
    a = start
    end = None
    last_at = 0
    while out.n < MAX_LEN:
        if a not in words or not in_block_range(a) or a > mach.pmask:
            break
        w = words[a]
        kind = classify(w)
        at, n0, mark = out.acc, out.n, len(out.lines)
        if kind is None:
            end = _tail(w, a, mach, out)
            last_at = at
            a += 1
            break
        if kind[0] == "mr":
            r = _mr(kind, w, a, mach, out, words)
            if r is False:
                del out.lines[mark:]
                out.acc, out.n = at, n0
                end = _tail(w, a, mach, out)
                last_at = at
                a += 1
                break
            last_at = at
            if isinstance(r, int):
                a = r
                continue
            if r is not None:
                end = r
                a += 1
                break
        elif kind[0] == "skip":
            _skip(w, a, mach, out)
            last_at = at
        elif kind[0] == "simple":
            out.emit(SIMPLE[kind[1]])
            out.acc += kind[2]; out.n += 1
            last_at = at
        elif kind[0] == "call":               # a fixed-cost handler, called as it is
            out.emit(f"T[{w}]()")
            out.acc += kind[2]; out.n += 1
            last_at = at
        else:
            break
        a += 1
    if out.n < 2:
        return None
    if end is None:                           # ran into something else: fall through
        out.leave(a, out.acc, out.n, 2)
    elif end == "loop":
        out.emit(f"cyc += {out.acc}\nic[0] += {out.n}\nif cyc + {last_at} >= stop:")
        out.emit(f"P = {start}\nreturn", 3)
    src = [f"def block_{start:o}{'x' if mach.ext else ''}{'d' if mach.dp else ''}():",
           f"    nonlocal {', '.join(REGISTERS)}",
           f"    if BE[{mach.base + start}] != EP:",
           f"        return stale({mach.base + start})",
           f"    if cyc + {last_at} >= stop:",
           f"        P = {start}",
           "        return step1()",
           "    while True:"]
    src += out.lines
    return "\n".join(src) + "\n", (start, a)

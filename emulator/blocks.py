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

The source is relocatable: every address that follows from the block's place (P,
a current-sector operand, the block's id) is written as a marker constant, an
offset from the block's sector, and ``place`` turns the compiled code's markers
into that block's addresses.  A program that copies itself through memory (as
AB16-CCT4 does, sector by sector) then compiles each shape of block once, not once
per copy, and the code that runs has plain constants, as if compiled in place.
"""
from __future__ import annotations

import re

from . import isa as ISA

MAX_LEN = 48              # instructions per block at most
RELOC = 1 << 48           # marker of an address: RELOC + offset from the block's sector
BLOCK_ID = 2 << 48        # marker of the block's id: BLOCK_ID + offset (core.build)
MARKED = RELOC >> 1       # constants from here on are markers (an offset may be < 0)
HLT_WORD = 0              # HLT: a path that reaches one is not the one a block follows
TURNS = "@turns"          # in a way out: the whole turns a looping block made (translate)
LAST = "@last"            # the start of a block's last instruction (translate)
SWAP = "A, B = B, A"
DYN_SHIFT = -1            # in ``words``: a shift the program keeps changing (core.block_key)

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
# the instructions whose constant effective address is written in place of ``ea``
# (none that combines ea with another constant, which the compiler would fold)
LITERAL_EA = {"LDA", "ANA", "ERA", "ADD", "SUB", "STA", "IMA", "STX", "MPY", "DAD", "DSB",
              "LDX", "IRS", "CAS"}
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
        self.sector = sector_of(start)
        self.lines = []
        self.acc = 0          # half-cycles from the block's start to this instruction
        self.n = 0            # instructions before this one
        self.ea = None        # the constant written for ``ea`` in this instruction
        # IAB swaps the names: while ``swapped``, the local A holds the machine's B
        # and B its A (the source is written with the names exchanged); a way out,
        # or a call of code that reads the registers, swaps them back first
        self.swapped = False
        self.varied = False   # an instruction of varying cost is in the block (DIV, NRM)

    def pos(self, a):
        """An address that follows from the block's place (not one a sector-0
        operand names), as a marker."""
        return RELOC + a - self.sector

    def emit(self, text, indent=2):
        if self.ea is not None:
            text = re.sub(r"\bea\b", self.ea, text)
        if self.swapped:
            text = re.sub(r"\b[AB]\b", lambda m: "B" if m.group() == "A" else "A", text)
        for ln in text.split("\n"):
            if ln:
                self.lines.append("    " * indent + ln)

    def unswap(self):
        """A and B back under their own names (before a call that reads them)."""
        if self.swapped:
            self.emit(SWAP)
            self.swapped = False

    def leave(self, p_expr, acc, n, indent):
        """Leave the block with P = p_expr after ``n`` instructions costing ``acc``."""
        if isinstance(p_expr, int):           # (a str is written as it is)
            p_expr = self.pos(p_expr)
        self.emit((f"{SWAP}\n" if self.swapped else "")
                  + f"P = {p_expr}\ncyc += {acc}{TURNS}\nreturn {n}{TURNS}", indent)

    def leave_before(self, a, indent):
        """Leave before the instruction at ``a`` (the interpreter runs it)."""
        if self.n == 0:
            self.emit((f"{SWAP}\n" if self.swapped else "")
                      + f"{TURNS}\nP = {self.pos(a)}\nreturn step1()", indent)
        else:
            self.leave(a, self.acc, self.n, indent)


def _ea_source(w, a, mach, out):
    """Effective address of the memory-reference word ``w`` at ``a`` (the rules of
    core.EA with P - 1 = a), as source setting ``ea``; returns the indirect
    half-cycles.  A pointer with a further flag leaves the block."""
    y = _direct_ea(w, a, mach)
    Y = out.pos(y) if w & 0o1000 else y         # a current-sector operand moves
    pm = mach.pmask
    if mach.ext:                               # indirect first, then the index (post)
        if w & 0x8000:
            out.emit(f"iw = M[{Y}]\nif iw & 0x8000:")
            out.leave_before(a, 3)
            ea = "(iw + M[0]) & 0o77777" if w & 0x4000 else "iw"
            out.emit(f"ea = ({ea}) & {pm}")
            return ISA.INDIRECT
        out.emit((f"ea = (M[0] + {Y}) & {0o77777 & pm}" if Y else f"ea = M[0] & {0o77777 & pm}")
                 if w & 0x4000 else f"ea = {Y}")
        return 0
    bank = y & 0o40000
    if w & 0x4000:
        yx = f"({bank} | (({Y} + M[0]) & 0o37777))"
    else:
        yx = None
    if not w & 0x8000:
        out.emit(f"ea = {yx} & {pm}" if yx else f"ea = {Y}")
        return 0
    # one level through a pointer, post-indexed if its tag says so (in the bank of
    # the pointer's address); a pointer with a further indirect flag: the interpreter
    out.emit(f"iw = M[{yx} & {pm}]" if yx else f"iw = M[{Y}]")
    out.emit("if iw & 0x8000:")
    out.leave_before(a, 3)
    # (a pointer with no flag is below '40000: no mask for it in a 16K or 32K memory)
    if pm & 0o37777 == 0o37777:
        out.emit(f"ea = {bank} | ((iw + M[0]) & 0o37777) if iw & 0x4000 else {bank} | iw" if bank
                 else "ea = (iw + M[0]) & 0o37777 if iw & 0x4000 else iw")
    else:
        v = "(iw + M[0] if iw & 0x4000 else iw)"
        out.emit(f"ea = {v} & {pm & 0o37777}")
    return ISA.INDIRECT


def _store(value, const_ea, out):
    """A store of ``value`` at ``ea``; returns the source to run after the rest of the
    instruction if it wrote a translated word (None for a low address, never one)."""
    if const_ea is not None and not in_block_range(const_ea):
        out.emit(f"M[0] = {value}" if const_ea == 0 else f"write_low(ea, {value})")
        return None
    if const_ea is None:
        out.emit(f"if ea & 0o37760:\n    M[ea] = {value}\nelse:\n    write_low(ea, {value})")
    else:
        out.emit(f"M[ea] = {value}")
    return "CF[ea]"


def _mr(kind, w, a, mach, out, words, seen, peek):
    """One memory-reference instruction; returns 'end' if it ends the block, 'loop' if
    it jumps back to the block's start, the address it goes on at (a jump forward, or
    where a pointer points now), None to go on, False if not translatable."""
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
            out.leave(const if w & 0o1000 else str(const), out.acc, out.n, 2)
            return "end"
        guess = _pointed(w, a, mach, peek)
        n = _ea_source(w, a, mach, out)
        if guess is not None and guess not in (a, out.start) and guess in words:
            # the block goes on where the pointer points now (a return, a switch
            # set once), and leaves if it points elsewhere
            out.emit(f"if ea != {out.pos(guess)}:")
            out.emit(f"if ea == {out.pos(a)}:", 3)
            out.leave_before(a, 4)
            out.leave("ea", out.acc + cost + n, out.n + 1, 3)
            out.acc += cost + n; out.n += 1
            return guess
        out.emit(f"if ea == {out.pos(a)}:")   # a jump to itself: the idle skip
        out.leave_before(a, 3)
        out.leave("ea", out.acc + cost + n, out.n + 1, 2)
        return "end"
    if name == "IRS" and const is not None and pn in words:
        w2 = words[pn]
        if w2 & 0o176000 == 0o002000 and _direct_ea(w2, pn, mach) == a:
            return False                       # IRS / JMP *-1: core.count_loop's
    if const is not None and name in LITERAL_EA:
        out.ea = str(out.pos(const) if w & 0o1000 else const)
        n = 0
    else:
        n = _ea_source(w, a, mach, out)
    total = out.acc + cost + n
    if name in MR_PLAIN:
        if name in ("DAD", "DSB"):
            out.unswap()                       # dpadd reads the registers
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
        hit = _store(f"(M[ea] & {keep}) | {out.pos(pn & ~keep & 0xFFFF)}", const, out)
        if hit:
            out.emit(f"if {hit}:\n    inval(ea)")
        out.leave(f"(ea + 1) & {mach.pmask}", total, out.n + 1, 2)
        out.acc = total; out.n += 1                    # (a block of one word and a JST)
        return "end"
    if name == "CAS":
        ways = [pn, (pn + 1) & mach.pmask, (pn + 2) & mach.pmask]    # A >, =, < M[ea]
        # the block goes on along the way run most often so far, else the first
        # that does not halt (a diagnostic's CAS / HLT / JMP on / HLT); the others
        # leave it (one test on the way it goes on, the other two behind it)
        k = next((i for i, x in enumerate(ways) if not _halts(x, words, mach)), 0)
        runs = [seen(x) for x in ways]
        if runs.count(max(runs)) == 1:
            k = runs.index(max(runs))
        if k == 1:
            out.emit("m = M[ea]\nif A != m:")
            out.emit("if A ^ 0x8000 > m ^ 0x8000:", 3)
            out.leave(ways[0], total, out.n + 1, 4)
            out.leave(ways[2], total, out.n + 1, 3)
        else:
            # (signed order: the sign bit flipped, then unsigned)
            out.emit("a = A ^ 0x8000\nm = M[ea] ^ 0x8000")
            out.emit(f"if a {'<=' if k == 0 else '>='} m:")
            out.emit("if a == m:", 3)
            out.leave(ways[1], total, out.n + 1, 4)
            out.leave(ways[2 - k], total, out.n + 1, 3)
        out.acc = total; out.n += 1
        return ways[k] if k else None
    if name == "IRS":
        out.emit("v = (M[ea] + 1) & 0xFFFF")
        hit = _store("v", const, out)
        if hit:
            out.emit(f"if {hit}:\n    inval(ea)")
            out.leave(f"{out.pos(pn)} if v else {out.pos((pn + 1) & mach.pmask)}",
                      total, out.n + 1, 3)
        out.emit("if not v:")
        out.leave((pn + 1) & mach.pmask, total, out.n + 1, 3)
        out.acc = total; out.n += 1
        return None
    return False


def _pointed(w, a, mach, peek):
    """Where the indirect, unindexed word ``w`` at ``a`` leads now through a pointer
    with no flag (not extended), or None."""
    if peek is None or mach.ext or w & 0o140000 != 0o100000:
        return None
    y = _direct_ea(w, a, mach)
    iw = peek(y)
    if iw & 0o140000:
        return None
    return ((y & 0o40000) | iw) & mach.pmask if mach.big else iw & mach.pmask


def _follow(a1, a2, seen):
    """Whether the way at ``a2`` has been run more often than the one at ``a1``."""
    return seen(a2) > seen(a1)


def _halts(a, words, mach):
    """Whether the word at ``a`` is a HLT or a direct JMP to one: a way a block does
    not follow when it has another (a diagnostic's stop on an error)."""
    w = words.get(a)
    if w is not None and w & 0o176000 == 0o002000 and not w & 0o140000:
        w = words.get(_direct_ea(w, a, mach))
    return w == HLT_WORD


def _direct_ea(w, a, mach):
    """The address of a direct, unindexed memory-reference word at ``a``."""
    y = w & 0o777
    if w & 0o1000:
        y |= a & 0o77000
    if mach.big:
        y |= a & 0o40000
    return y & mach.pmask


def _skip(w, a, mach, out, words, seen):
    """A skip; returns the address the block goes on at: the way run more often so
    far (``seen``), else the next word unless that is a HLT (a diagnostic's "test /
    HLT on error"); past it for SKP."""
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
    cost = ISA.FETCH + ISA.SKIP_EXTRA
    a1, a2 = (a + 1) & mach.pmask, (a + 2) & mach.pmask
    cond = " or ".join(f"({t})" for t in terms)
    if not terms:                             # SKP always skips; reversed, never
        go_on = a1 if w & 0o1000 else a2
    elif _follow(a1, a2, seen) if seen(a1) != seen(a2) else _halts(a1, words, mach):
        out.emit(f"if {f'not ({cond})' if w & 0o1000 else cond}:")     # no skip
        out.leave(a1, out.acc + cost, out.n + 1, 3)
        go_on = a2
    else:
        out.emit(f"if {cond if w & 0o1000 else f'not ({cond})'}:")     # a skip
        out.leave(a2, out.acc + cost, out.n + 1, 3)
        go_on = a1
    out.acc += cost; out.n += 1
    return go_on


def _tail(w, a, mach, out):
    """The block's last instruction, one it does not translate (I/O, HLT, DIV, a
    loop core.py skips...): its interpreter handler, called where the interpreter
    would call it (P past it, the time at its start); whatever it does to P, the
    time, the tables or ``stop`` takes effect after the block."""
    out.unswap()
    out.emit(f"cyc += {out.acc}\nP = {out.pos((a + 1) & mach.pmask)}\n"
             f"cyc += (T[{w}] or decode_into({w}))()\nreturn {out.n + 1}")
    out.n += 1
    return "tail"


def _dyn_shift(a, mach, out):
    """The word at ``a``, a shift when translated that the program keeps changing:
    run by the handler of the word there when the block runs (its time beyond a
    fetch added, the block going on only if its last instruction still starts before
    ``stop``, P as the handler leaves it: an illegal one stops); the block leaves
    before it if it is no longer a shift."""
    out.unswap()
    out.emit(f"w = M[{out.pos(a)}]\nif w & 0o176000 != 0o040000:")
    out.leave_before(a, 3)
    out.emit(f"P = {out.pos((a + 1) & mach.pmask)}\n"
             f"cyc += (T[w] or decode_into(w))() - {ISA.FETCH}\nif cyc + {LAST} >= stop:")
    out.emit(f"cyc += {out.acc + ISA.FETCH}{TURNS}\nreturn {out.n + 1}{TURNS}", 3)
    out.acc += ISA.FETCH; out.n += 1
    out.varied = True


def translate(start, words, classify, mach, seen=lambda a: 0, peek=None):
    """Source of the block starting at ``start`` (``words``: address -> word, enough
    of memory from ``start`` on; ``classify(w)`` says what the interpreter makes of a
    word, see core.build; ``seen(a)`` how often the word at ``a`` has run, roughly,
    which decides the way a block follows from a skip or a CAS) and the addresses it
    covers (start, end); None if fewer than two instructions can be translated."""
    out = _Writer(start)
    a = start
    end = None
    last_at = 0
    hi = start                                # past the last word read
    dp = mach.dp                              # the mode now (DBL and SGL change it)
    while out.n < MAX_LEN:
        if a not in words or not in_block_range(a) or a > mach.pmask:
            break
        w = words[a]
        hi = max(hi, a + 1)
        at, n0, mark = out.acc, out.n, len(out.lines)
        if w == DYN_SHIFT:
            _dyn_shift(a, mach, out)
            last_at = at
            a += 1
            continue
        kind = classify(w, dp)
        if kind is None:
            end = _tail(w, a, mach, out)
            last_at = at
            a += 1
            break
        if kind[0] == "vary":                 # DIV, NRM: the interpreter's handler, its
            # cost beyond ``kind[1]`` added to the time; the block goes on only if its
            # last instruction still starts before ``stop``
            out.unswap()
            out.emit(f"P = {out.pos((a + 1) & mach.pmask)}\n"
                     f"cyc += (T[{w}] or decode_into({w}))() - {kind[1]}\n"
                     f"if cyc + {LAST} >= stop:")
            out.leave((a + 1) & mach.pmask, at + kind[1], out.n + 1, 3)
            out.acc += kind[1]; out.n += 1
            out.varied = True
            last_at = at
        elif kind[0] == "mr":
            r = _mr(kind, w, a, mach, out, words, seen, peek)
            out.ea = None
            if r == "loop" and (dp != mach.dp or out.varied):
                # back to the start in another mode, or turns of varying length
                out.leave(start, out.acc, out.n, 2)
                r = "end"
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
            last_at = at
            a = _skip(w, a, mach, out, words, seen)
            continue
        elif kind[0] == "simple" and kind[1] == "IAB":
            out.emit("SC = B & 0o77")         # (A and B: their names exchanged)
            out.swapped = not out.swapped
            out.acc += kind[2]; out.n += 1
            last_at = at
        elif kind[0] == "simple":
            out.emit(SIMPLE[kind[1]])
            out.acc += kind[2]; out.n += 1
            last_at = at
        elif kind[0] == "mode":               # DBL, SGL: its handler changes the tables
            out.emit(f"(T[{w}] or decode_into({w}))()")
            out.acc += kind[2]; out.n += 1
            last_at = at
            dp = kind[1]
        elif kind[0] == "call":               # a fixed-cost handler, called as it is
            # (decoded on first use: the translation may be another machine's)
            out.unswap()
            out.emit(f"(T[{w}] or decode_into({w}))()")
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
        out.unswap()                          # the next turn starts with A and B as named
    out.lines = [ln.replace(LAST, str(last_at)) for ln in out.lines]
    ident = BLOCK_ID + start - out.sector
    src = [f"def {block_name(start - out.sector, mach)}():",
           f"    nonlocal {', '.join(REGISTERS)}",
           f"    if BE[{ident}] != EP:",
           f"        return stale({ident})",
           f"    if cyc + {last_at} >= stop:",
           f"        P = {out.pos(start)}",
           "        return step1()"]
    if end == "loop":
        # the turns whose last instruction starts before ``stop``, counted in advance
        # (nothing a block runs moves ``stop``); a way out adds the whole turns made
        turn, count = out.acc, out.n
        src += [f"    n = (stop - cyc - {last_at + 1}) // {turn} + 1",
                "    for t in range(n):"]
        src += _turns(out.lines, turn, count) or ["        pass"]
        src += [f"    cyc += {turn} * n", f"    P = {out.pos(start)}",
                f"    return {count} * n"]
    else:
        src.append("    while True:")
        src += _turns(out.lines, 0, 0)
    return "\n".join(src) + "\n", (start, hi)


def _turns(lines, turn, count):
    """A block's body with the whole turns of a looping block (``turn`` half-cycles
    and ``count`` instructions each, ``t`` of them made) added at its ways out."""
    out = []
    for ln in lines:
        if TURNS not in ln:
            out.append(ln)
        elif ln.strip() == TURNS:             # before step1(): the turns made so far
            if turn:
                pad = ln[:len(ln) - len(ln.lstrip())]
                out += [f"{pad}cyc += {turn} * t", f"{pad}ic[0] += {count} * t"]
        elif turn:
            out.append(ln.replace(TURNS, f" + {turn if ln.lstrip()[0] == 'c' else count} * t"))
        else:
            out.append(ln.replace(TURNS, ""))
    return out


def sector_of(start):
    """The address the markers of a block starting at ``start`` count from."""
    return start & 0o77000


def block_name(start, mach):
    return f"block_{start:o}{'x' if mach.ext else ''}{'d' if mach.dp else ''}"


def markers_kept(src, code):
    """Whether every marker constant of the compiled code is one the source wrote
    (none folded with another constant by the compiler; dead code may drop some)."""
    # (every marker has 15 digits and no other number written has as many, so a
    # marker's digits in the source are that marker)
    return all(str(c) in src for c in code.co_consts if type(c) is int and c >= MARKED)


def place(code, start, mach):
    """The code of a block compiled from relocatable source, for the block starting
    at ``start``: its markers replaced by that block's addresses and id."""
    s = sector_of(start)
    consts = tuple(c if type(c) is not int or c < MARKED else
                   (c - BLOCK_ID + s + mach.base if c >= BLOCK_ID - MARKED else c - RELOC + s)
                   for c in code.co_consts)
    name = block_name(start, mach)
    return code.replace(co_consts=consts, co_name=name, co_qualname=name)

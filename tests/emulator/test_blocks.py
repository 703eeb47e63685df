"""Translated blocks (emulator/blocks.py) give the machine the interpreter gives.

Every program here runs twice, with blocks and without (``Machine(blocks=False)``:
the interpreter alone), and everything is compared: the reason it stopped, the
half-cycles, the instruction count, all of memory, the registers, the instants of
every interrupt taken and of every I/O a device saw.  The programs are seeded random
mixtures of every instruction a block translates (and some it does not; in
single and double precision on the H316), with
indexed and indirect operands (pointers with further flags too), skips, CAS, IRS
counters, subroutines, self-modifying code (IRS on an instruction word, stores into
another block), interrupts at random instants and the run's limit falling anywhere;
on the DDP-116 (8K) and the H316 (32K, non-extended; its interrupts run extended).
The control program and Honeywell's diagnostics are compared the same way through
their cycle goldens (tests/dap, tests/emulator/test_diagnostics.py).
"""
import random

import pytest

from emulator import isa
from emulator.io import Device
from emulator.machine import Machine

HLT, ENB, SMK = 0o000000, 0o000401, 0o170020
DXA, EXA = 0o000011, 0o000013
JMP, LDA, ADD, SUB, ANA, ERA = 0o002000, 0o004000, 0o014000, 0o016000, 0o006000, 0o012000
STA, IMA, JST, CAS, IRS, MPY, DIV = 0o010000, 0o026000, 0o020000, 0o022000, 0o024000, \
    0o034000, 0o036000
STX = 0o032000
LDX = STX | 0o040000
CUR, IDX, IND = 0o001000, 0o040000, 0o100000
DEV = 0o30

CODE, SUB_AT, HANDLER, DATA_CUR = 0o1000, 0o1600, 0o1700, 0o1740


@pytest.fixture(autouse=True)
def translate_early(monkeypatch):
    """Blocks from the second time an address is reached (core.HOT), so that these
    short programs run mostly as blocks, dropped and translated again."""
    from emulator import core
    monkeypatch.setattr(core, "HOT", 2)
DATA, PTRS, CONSTS = 0o300, 0o200, 0o100


class Ticker(Device):
    """Requests an interrupt at every instant of ``irqs``; records the OCPs and SKSs
    the program makes (machine time of each)."""
    name = "ticker"
    mask_bit = 0o000010

    def __init__(self, irqs, ready_every):
        self.irqs = irqs
        self.ready_every = ready_every
        self.seen = []

    def attach(self, bus):
        super().attach(bus)
        for t in self.irqs:
            self.clock.at(t, lambda: self.bus.irq(self.mask_bit, True))

    def ocp(self, fn, dev):
        self.seen.append(("ocp", self.clock.now))
        self.bus.irq(self.mask_bit, False)

    def sks(self, fn, dev):
        self.seen.append(("sks", self.clock.now))
        return (self.clock.now // self.ready_every) % 2 == 1


def operand(rng):
    """A memory-reference operand: sector 0 data, current-sector data, indexed, or
    through a pointer (plain, or one with an index or a further indirect flag)."""
    k = rng.random()
    if k < 0.3:
        return rng.randrange(DATA, DATA + 0o60)
    if k < 0.45:
        return CUR | (rng.randrange(DATA_CUR, DATA_CUR + 0o30) & 0o777)
    if k < 0.6:
        return IDX | rng.randrange(DATA, DATA + 0o40)
    if k < 0.9:
        return IND | rng.randrange(PTRS, PTRS + 0o20)
    return IND | IDX | rng.randrange(PTRS, PTRS + 0o20)


def straight(rng, n, full):
    """``n`` random instructions that do not transfer control (skips aside); the
    516's too if ``full``."""
    operate = sorted(w for w, name in isa.GENERIC_A.items()
                     if full or name not in isa.NOT_ON_116)
    out = []
    for _ in range(n):
        k = rng.random()
        if k < 0.45:
            op = rng.choice([LDA, ADD, SUB, ANA, ERA, STA, IMA, LDA, ADD, STA, MPY])
            out.append(op | operand(rng))
        elif k < 0.6:
            out.append(rng.choice(operate))
        elif k < 0.68:
            fn = rng.choice([0, 1, 2, 4, 5, 6, 0o10, 0o11, 0o12, 0o14, 0o15, 0o16] +
                            ([3, 7, 0o13, 0o17] if full else []))
            out.append(0o040000 | fn << 6 | ((64 - rng.randrange(0, 17)) & 0o77))
        elif k < 0.78:
            out += [0o100000 | rng.randrange(0, 0o2000),         # a skip, any tests,
                    LDA | rng.randrange(DATA, DATA + 0o60)]       # over an LDA
        elif k < 0.83:
            out.append(rng.choice([0o000201, 0o000041]))          # IAB, SCA
        elif k < 0.87:                                            # X = a small number
            c = rng.randrange(CONSTS, CONSTS + 8)
            out += [LDX | c, STX | rng.randrange(DATA, DATA + 0o60)] if full else \
                [LDA | c, STA | 0]
        elif k < 0.88 and full:                                   # DBL, DLD/DAD/DSB/DST, SGL
            out += ([0o000007] + [rng.choice([LDA, ADD, SUB, STA]) | operand(rng)
                                  for _ in range(rng.randrange(1, 5))] + [0o000005])
        elif k < 0.9:
            out += [0o070000 | 1 << 6 | DEV, 0o140040]           # SKS (ends a block), CRA
        elif k < 0.93:
            out.append(DIV | operand(rng))
        elif k < 0.96:                                            # CAS, 3 ways on
            out += [CAS | operand(rng), 0o140040, 0o140401]
        else:
            out += [IRS | rng.randrange(DATA, DATA + 0o60), 0o140040]   # IRS, CRA
    return out


def program(seed, model, ext=False, full=None):
    """A main loop of random straight runs, a subroutine call, a self-modified LDA,
    a counted delay loop and a store into code, repeated by an IRS counter; in
    extended mode (EXA first) if ``ext``; ``full``: the 516's instructions too."""
    rng = random.Random(seed)
    full = isa.MODELS[model].full_516 if full is None else full
    mem = {}
    mem[CONSTS] = [rng.randrange(0, 8) for _ in range(8)] + [rng.randrange(1, 16),
                                                              ADD | rng.randrange(DATA, DATA + 8)]
    mem[DATA] = [rng.randrange(0, 0x10000) for _ in range(0o100)]
    mem[DATA_CUR] = [rng.randrange(0, 0x10000) for _ in range(0o30)]
    ptrs = []
    for i in range(0o20):                  # the last eight may point to the first eight
        k = rng.random()
        t = rng.randrange(DATA, DATA + 0o60)
        ptrs.append(t if k < 0.7 else (t | IDX) if k < 0.85 or i < 8 else
                    (IND | PTRS + rng.randrange(8)))
    mem[PTRS] = ptrs
    code = []
    code += straight(rng, full=full, n=rng.randrange(3, 12))
    code += [JST | CUR | (SUB_AT & 0o777)]
    code += straight(rng, full=full, n=rng.randrange(2, 10))
    selfmod = CODE + len(code)
    code += [LDA | DATA, IRS | CUR | (selfmod & 0o777)]     # walks LDA over DATA
    code += [LDA | CONSTS + 8, 0o140407, STA | 0o62, IRS | 0o62]      # TCA; a delay loop
    code += [JMP | CUR | ((CODE + len(code) - 1) & 0o777)]
    code += straight(rng, full=full, n=rng.randrange(2, 10))
    target = CODE + rng.randrange(0, len(code))
    if rng.random() < 0.4:                 # an ADD stored over one of the loop's words
        code += [LDA | CONSTS + 9, STA | CUR | (target & 0o777)]
    code += [IRS | 0o77, JMP | CUR | (CODE & 0o777), HLT]
    mem[CODE] = code
    sub = [0] + straight(rng, full=full, n=rng.randrange(1, 8))
    sub.append(JMP | IND | CUR | (SUB_AT & 0o777))
    mem[SUB_AT] = sub
    handler = [0, STA | 0o60, 0o030000 | DEV, LDA | 0o60, ENB]
    if isa.MODELS[model].has_ext and not ext:
        handler.append(DXA)               # back to non-extended mode at the return JMP
    handler.append(JMP | IND | CUR | (HANDLER & 0o777))
    mem[HANDLER] = handler
    mem[0o63] = [HANDLER]
    mem[0o77] = [(-rng.randrange(20, 60)) & 0xFFFF]
    mem[0o40] = [LDA | 0o45, SMK, EXA if ext else 0o140040, ENB, JMP | IND | 0o46,
                 Ticker.mask_bit, CODE]
    irqs = sorted(rng.sample(range(100, 12_000), rng.randrange(0, 20)))
    return mem, irqs, rng.randrange(7, 200), rng.choice([None, rng.randrange(50, 90_000)])


def run(model, mem, irqs, ready_every, limit, *, blocks, memory_words=None, slices=1,
        illegal="stop"):
    m = Machine(model, memory_words=memory_words, blocks=blocks, illegal=illegal)
    dev = m.bus.attach(Ticker(irqs, ready_every), DEV)
    for a, ws in mem.items():
        m.deposit(a, ws)
    log = []
    m.cpu.log_interrupts(log)
    m.cpu.p = 0o40
    end = 200_000 if limit is None else limit
    reason = ""
    for i in range(slices):                # the run cut in slices, as the tools do
        reason = m.cpu.run(end * (i + 1) // slices)
        if reason != "limit":
            break
    return dict(reason=reason, cycles=m.cpu.cycles, instructions=m.cpu.instructions,
                registers=m.cpu.registers(), memory=list(m.memory), interrupts=log,
                io=dev.seen)


def same_both_ways(model, mem, irqs, ready_every, limit, **kw):
    fast = run(model, mem, irqs, ready_every, limit, blocks=True, **kw)
    slow = run(model, mem, irqs, ready_every, limit, blocks=False, **kw)
    for key in slow:
        assert fast[key] == slow[key], key
    return fast


@pytest.mark.parametrize("model,words,ext", [("ddp116", None, False), ("h316", 32768, False),
                                            ("h316", 8192, False), ("h316", 32768, True)])
@pytest.mark.parametrize("seed", range(40))
def test_random_programs_same_both_ways(model, words, ext, seed):
    mem, irqs, ready_every, limit = program(seed, model, ext)
    r = same_both_ways(model, mem, irqs, ready_every, limit, memory_words=words,
                       slices=1 + seed % 3)
    assert r["instructions"] > 50


@pytest.mark.parametrize("seed", range(10))
def test_illegal_words_run_as_nop_same_both_ways(seed):
    """A DDP-116 told to run the 516's words as NOPs (monitor --illegal nop)."""
    mem, irqs, ready_every, limit = program(seed, "ddp116", full=True)
    r = same_both_ways("ddp116", mem, irqs, ready_every, limit, illegal="nop")
    assert r["instructions"] > 50


def test_blocks_are_used_and_dropped():
    """Not a timing: a loop is translated once, runs as one block, and a store into
    it (from the program, and from outside between runs) is seen at once."""
    from emulator import core
    prog = [LDA | 0o300, ADD | 0o301, STA | 0o300, IRS | 0o302, JMP | CUR | 0, HLT]
    m = Machine("ddp116")
    m.deposit(0o1000, prog)
    m.deposit(0o300, [0, 3, (-1000) & 0xFFFF])
    m.cpu.p = 0o1000
    assert m.cpu.run() == "HLT"
    assert m.memory[0o300] == 3000 and m.cpu.instructions == 5 * 1000
    assert m.cpu.blocks() == 1 and any(src.startswith("def block_0()") for src in core._BLOCK_CODE)
    # from outside: ADD becomes SUB
    m.deposit(0o1001, [SUB | 0o301])
    m.deposit(0o302, [(-10) & 0xFFFF])
    m.cpu.p = 0o1000
    assert m.cpu.run() == "HLT" and m.memory[0o300] == 3000 - 30
    # by the program itself, inside the block: each turn stores the word at 0o303
    # over the loop's ADD, which runs a few words later; the second turn makes it SUB
    loop = [LDA | 0o303, STA | CUR | 0o3, LDA | 0o300, ADD | 0o301, STA | 0o300,
            LDA | 0o304, STA | 0o303, IRS | 0o302, JMP | CUR | 0, HLT]
    for blocks in (True, False):
        m = Machine("ddp116", blocks=blocks)
        m.deposit(0o1000, loop)
        m.deposit(0o300, [0, 3, (-100) & 0xFFFF, ADD | 0o301, SUB | 0o301])
        m.cpu.p = 0o1000
        assert m.cpu.run() == "HLT"
        assert m.memory[0o300] == (3 - 3 * 99) & 0xFFFF and m.cpu.cycles == 100 * 36 - 2 + 3
        assert m.cpu.instructions == 100 * 9 - 1 + 1 and (m.cpu.blocks() > 0) == blocks


def guarded(rng, n, full, at):
    """``n`` random straight runs, each behind a guard a diagnostic would write: a skip
    or a CAS with a HLT (or a JMP to one) on the way it should not take; ``at``: the
    address of the first word."""
    out = []

    def here():
        return CUR | ((at + len(out)) & 0o777)
    for _ in range(n):
        out += straight(rng, n=rng.randrange(1, 5), full=full)
        k = rng.random()
        if k < 0.3:                      # a skip that passes, over a HLT
            out += [0o140040, rng.choice([SZE, 0o100400, 0o100100]), HLT]
        elif k < 0.55:                   # a skip over a JMP to a HLT
            out += [0o140040, SZE]
            out += [JMP | (here() + 2) & 0o1777, JMP | (here() + 3) & 0o1777, HLT]
        elif k < 0.8:                    # CAS / HLT (or a JMP to one) / JMP on / HLT
            c = rng.randrange(DATA, DATA + 0o60)
            out.append(LDA | c)
            first = HLT if rng.random() < 0.5 else JMP | (here() + 3) & 0o1777
            out += [CAS | c, first, JMP | (here() + 5) & 0o1777, HLT, HLT]
        else:                            # SKP over anything; NOP
            out += [0o100000, rng.randrange(0, 0x10000), 0o101000]
    return out


@pytest.mark.parametrize("model,words", [("ddp116", None), ("h316", 32768)])
@pytest.mark.parametrize("seed", range(20))
def test_guarded_programs_same_both_ways(model, words, seed):
    """Blocks go on past a guard's HLT (blocks._halts): the way taken, the time and
    everything else as in the interpreter (the last HLT reached by a skip not taken)."""
    mem, irqs, ready_every, limit = program(seed, model)
    rng = random.Random(1000 + seed)
    full = isa.MODELS[model].full_516
    code = guarded(rng, 12, full, CODE)
    # and one that fails at the j-th pass, where a block made long before leaves for it
    j = rng.randrange(3, 15)
    mem[DATA + 0o70] = [(mem[0o77][0] + j) & 0xFFFF]
    code += [LDA | 0o77, SUB | DATA + 0o70, 0o101040, HLT]
    mem[CODE] = code + [IRS | 0o77, JMP | CUR | (CODE & 0o777), SZE, HLT]
    r = same_both_ways(model, mem, irqs, ready_every, limit, memory_words=words)
    assert r["instructions"] > 50


ROUTINE_DATA = 0o40
SZE = 0o100040


def routine(base):
    """A subroutine at ``base`` with its data in its own sector (current-sector
    operands, a pointer, a counted loop, a guard) and one sector-0 operand."""
    d = lambda k: CUR | ((base + ROUTINE_DATA + k) & 0o777)
    code = [0, LDA | d(0), ADD | DATA, STA | d(1), IRS | d(2), JMP | CUR | ((base + 1) & 0o777),
            LDA | IND | d(3), ERA | d(4), SZE, HLT, LDA | d(5), STA | d(2),
            JMP | IND | CUR | (base & 0o777)]
    return code + [0] * (ROUTINE_DATA - len(code)) + [
        5, 0, (-4) & 0xFFFF, base + ROUTINE_DATA + 4, 0o1234, (-4) & 0xFFFF]


def copies(model, words, ext, bases, blocks):
    """Run ``routine`` copied to every address of ``bases``, each called in turn
    through a pointer, twice over; the machine's state after."""
    m = Machine(model, memory_words=words, blocks=blocks)
    driver = [EXA] if ext else []
    for i, b in enumerate(bases):
        m.deposit(b, routine(b))
        m.deposit(0o200 + i, [b])
        driver.append(JST | IND | (0o200 + i))
    m.deposit(0o1000, driver + [IRS | 0o300 + 0o77, JMP | 0o1000 + len(driver) * 0, HLT])
    m.deposit(DATA, [7])
    m.deposit(DATA + 0o77, [(-2) & 0xFFFF])
    m.cpu.p = 0o1000
    reason = m.cpu.run(2_000_000)
    return dict(reason=reason, cycles=m.cpu.cycles, instructions=m.cpu.instructions,
                registers=m.cpu.registers(), memory=list(m.memory))


@pytest.mark.parametrize("model,words,ext,bases", [
    ("ddp116", None, False, [0o2100, 0o3100, 0o6100, 0o7700]),
    ("h316", 32768, False, [0o2100, 0o3100, 0o37100, 0o37700]),
    ("h316", 32768, True, [0o2100, 0o40100, 0o41100, 0o77100, 0o77700]),
])
def test_copies_of_code_same_both_ways(model, words, ext, bases):
    """The same code at other places (a program that moves itself, as AB16-CCT4 does)
    runs as the interpreter runs it, a copy at the top of memory or a bank's start too."""
    fast = copies(model, words, ext, bases, True)
    slow = copies(model, words, ext, bases, False)
    assert fast == slow
    assert fast["reason"] == "HLT" and fast["memory"][DATA + 0o77] == 0


def test_copies_of_code_compile_once():
    """Not a timing: a block's code, once compiled, serves its copies in other sectors."""
    from emulator import core
    copies("ddp116", None, False, [0o4200], True)
    before = len(core._BLOCK_CODE)
    copies("ddp116", None, False, [0o2200, 0o3200, 0o5200, 0o6200], True)
    assert len(core._BLOCK_CODE) == before


def test_a_second_machine_runs_the_first_ones_blocks(monkeypatch):
    """Translations are shared by machines of one kind (core._TRANSLATED) and placed
    from the 4th visit (core.HOT_KNOWN): a second machine runs the first one's block,
    whose shift the first one ran and it has not yet (its handler table starts
    empty), as the interpreter runs the program."""
    from emulator import core
    monkeypatch.setattr(core, "HOT", 32)
    LGR1 = 0o040000 | 0o4 << 6 | 0o77          # LGR 1
    NOP = 0o101000
    code = [LDA | 0o200, SZE, JMP | CUR | 0o6, LGR1, IRS | 0o201, JMP | CUR | 0,
            IRS | 0o200, NOP, JMP | CUR | 0]

    def run_it(blocks, first_zero):
        m = Machine("h316", memory_words=32768, blocks=blocks)
        m.deposit(0o1000, code)
        m.deposit(0o200, [0 if first_zero else (-10) & 0xFFFF, (-100) & 0xFFFF])
        m.cpu.p = 0o1000
        reason = m.cpu.run(40_000)
        return reason, m.cpu.cycles, m.cpu.instructions, m.cpu.registers(), list(m.memory)
    first = run_it(True, True)               # the block follows the skip, into LGR
    assert first == run_it(False, True)
    assert run_it(True, False) == run_it(False, False)


PTR, PTR_A, PTR_B = 0o370, 0o371, 0o372


@pytest.mark.parametrize("model,words", [("ddp116", None), ("h316", 32768)])
@pytest.mark.parametrize("seed", range(10))
def test_jumps_through_a_switched_pointer_same_both_ways(model, words, seed):
    """A block goes on where a ``JMP*``'s pointer pointed when it was translated
    (blocks._pointed) and leaves where it points elsewhere: here a pointer the
    program switches between two places every turn, with DBL/SGL runs (the 516's
    words after them decoded in the other mode) in between."""
    mem, irqs, ready_every, limit = program(seed, model)
    rng = random.Random(2000 + seed)
    full = isa.MODELS[model].full_516
    head = straight(rng, rng.randrange(1, 6), full) + [JMP | IND | PTR]
    way_a = straight(rng, rng.randrange(1, 6), full) + [LDA | PTR_B, STA | PTR]
    way_b = straight(rng, rng.randrange(1, 6), full) + [LDA | PTR_A, STA | PTR]
    a = CODE + len(head)
    b = a + len(way_a) + 1
    end = b + len(way_b)
    code = head + way_a + [JMP | CUR | (end & 0o777)] + way_b
    code += [IRS | 0o77, JMP | CUR | (CODE & 0o777), HLT]
    assert end - CODE < 0o600                 # (the code stays below SUB_AT)
    mem[CODE] = code
    mem[PTR] = [a if seed % 2 else b, a, b]
    r = same_both_ways(model, mem, irqs, ready_every, limit, memory_words=words)
    assert r["instructions"] > 50


@pytest.mark.parametrize("model,words", [("ddp116", None), ("h316", 32768)])
@pytest.mark.parametrize("seed", range(10))
def test_a_shift_the_program_counts_up_same_both_ways(model, words, seed):
    """A shift word the program keeps changing (an IRS on it each turn: AB16-CCT4's
    shift tests) is run inside the block as the shift it is when it runs
    (blocks.DYN_SHIFT), of whatever count and kind, an illegal one too; the block
    leaves before it once it is no longer a shift (here a JMP through X)."""
    mem, irqs, ready_every, limit = program(seed, model)
    rng = random.Random(3000 + seed)
    full = isa.MODELS[model].full_516
    before = straight(rng, rng.randrange(1, 5), full)
    after = straight(rng, rng.randrange(1, 5), full)
    at = CODE + len(before)
    # (counting up into the 516's shift codes, illegal on the DDP-116; on the H316 up
    # to 0o042000, JMP 0,1)
    top = 0o041777 if full else 0o041677
    shift = top - rng.randrange(10, 40) if seed % 2 else 0o040000 | rng.randrange(0, 0o1300)
    mem[CODE] = before + [shift] + after + [IRS | CUR | (at & 0o777), IRS | 0o77,
                                            JMP | CUR | (CODE & 0o777), HLT]
    r = same_both_ways(model, mem, irqs, ready_every, limit, memory_words=words)
    assert r["instructions"] > 50


SUB_A, SUB_B, SUB_PTR = 0o1400, 0o1500, 0o373


@pytest.mark.parametrize("model,words", [("ddp116", None), ("h316", 32768)])
@pytest.mark.parametrize("seed", range(10))
def test_a_word_and_a_jst_same_both_ways(model, words, seed):
    """One word and a JST are a block (DAP-16's buffer clear: LDA / JST* / JMP back):
    here through a pointer the subroutines switch between them, a direct JST as
    well, one subroutine storing an index flag into the other's return word (a JST
    keeps it: its JMP* returns through X) and over the other's JMP* (a store into a
    block)."""
    mem, irqs, ready_every, limit = program(seed, model)
    rng = random.Random(4000 + seed)
    full = isa.MODELS[model].full_516
    d = rng.randrange(DATA, DATA + 0o60)
    code = [LDA | d, JST | IND | SUB_PTR, JMP | CUR | ((CODE + 4) & 0o777), HLT,
            rng.choice([LDA | d, 0o140040]), JST | CUR | (SUB_B & 0o777),
            IRS | 0o77, JMP | CUR | (CODE & 0o777), HLT]
    mem[CODE] = code
    ret_a = JMP | IND | CUR | (SUB_A & 0o777)
    mem[SUB_A] = [0] + straight(rng, rng.randrange(1, 4), full) + [
        LDA | CONSTS + 10, STA | SUB_PTR, 0o140040, STA | 0, ret_a]      # X = 0
    mem[SUB_B] = [0] + straight(rng, rng.randrange(1, 4), full) + [
        LDA | CONSTS + 11, STA | SUB_PTR, LDA | CONSTS + 12, STA | CUR | (SUB_A & 0o777),
        LDA | CONSTS + 13, STA | CUR | ((SUB_A + len(mem[SUB_A]) - 1) & 0o777),
        JMP | IND | CUR | (SUB_B & 0o777)]
    mem[CONSTS + 10] = [SUB_B if seed % 2 else SUB_A, SUB_A, IDX, ret_a]
    mem[SUB_PTR] = [SUB_A]
    r = same_both_ways(model, mem, irqs, ready_every, limit, memory_words=words)
    assert r["instructions"] > 50

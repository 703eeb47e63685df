"""The Series 16 processor core: registers, decoding and every instruction's handler.

Why it is built this way: a Python emulator reaches millions of instructions per
second only if the hot loop is a few bytecodes long.  The register file therefore
lives in closure cells of one builder function, ``build``; every one of the 65,536
possible instruction words is decoded once, on first use, into a small handler, and
the loop is just "fetch, look up, call, add the cost" until the next scheduled
device event.  Each handler returns its cost in half-cycles, all from
``emulator/isa.py`` (the constants below; handlers take theirs as a default
argument, the fastest name Python looks up).

The memory-reference handlers, one per instruction and addressing mode, are the
part between the GENERATED markers: written by ``tools/gen_core.py`` (run
``python3 -m tools.gen_core`` after changing it or isa.py's costs; a test checks
the file is up to date).  Everything else here is written by hand.

Semantics follow ../shared/research/series16-isa.md; the points where the sources
disagree are decided in docs/emulator.md (one place), and marked "choice" below.
``emulator/cpu.py`` wraps the core in the ``CPU`` class.
"""
from __future__ import annotations

import types

from . import blocks as BLK
from . import isa as ISA
from .divide import USUAL_STEPS as USUAL_DIV_STEPS
from .divide import divide as hsa_divide

INDIRECT = ISA.INDIRECT                      # per indirect level
IO_COST = ISA.FETCH + ISA.IO_EXTRA           # OCP SKS INA OTA SMK OTK
SKIP_COST = ISA.FETCH + ISA.SKIP_EXTRA
OPR_COST = ISA.FETCH + ISA.OPERATE_EXTRA
JMP_COST = ISA.FETCH + ISA.MR[0o01][1]
B_COST = {name: ISA.FETCH + extra for name, extra in ISA.GENERIC_B.values()}
HOT = 32                # a block is translated the 32nd time its start is reached
HOT_KNOWN = 4           # or the 4th, if this kind of machine has translated it before
WR_MAX = 8              # a word stored into under blocks this often is interpreted
SHIFT_MEMO = 4096       # results a shift word remembers
COUNTED_MARGIN = 8      # an instruction-counted run's last instructions: interpreted
_BLOCK_CODE = {}        # block source -> code object, shared by every machine built
_TRANSLATED = {}        # machine kind -> build()'s translated: shared the same way
_PLACED = {}            # (block source, place, mode's id base) -> its placed code


def _compile_block(src):
    """The code object of a block's function, compiled as a closure over the names
    of build() (blocks.FREE), so it reads and assigns the same register cells; its
    addresses are still markers (blocks.place)."""
    code = _BLOCK_CODE.get(src)
    if code is None:
        wrapper = ("def _cells():\n    " + " = ".join(BLK.FREE) + " = None\n"
                   + "".join("    " + ln + "\n" for ln in src.splitlines()))
        outer = compile(wrapper, "<emulator block>", "exec").co_consts[0]
        code = next(c for c in outer.co_consts if isinstance(c, types.CodeType))
        if not BLK.markers_kept(src, code):
            raise AssertionError(f"a block's address markers were folded:\n{src}")
        _BLOCK_CODE[src] = code
    return code


def _placed(src, p, mach):
    """A block's code placed at ``p`` (blocks.place), kept: a block dropped by a store
    into its words is often made again at the same place from the same words."""
    key = (src, p, mach.base)
    code = _PLACED.get(key)
    if code is None:
        if len(_PLACED) > 1 << 15:
            _PLACED.clear()
        code = _PLACED[key] = BLK.place(_compile_block(src), p, mach)
    return code


def build(cfg, M, bus, clock, devtab, ic):
    model = cfg.model
    A = 0; B = 0; P = 0; C = 0; SC = 0
    cyc = 0                 # machine time in half-cycles (mirrored into clock.now)
    stop = 0                # the inner loop runs while cyc < stop
    cap = 0                 # what run() bounds stop by, events aside (unwake)
    PI = False; enb = 0; mask = 0
    EXT = False; ext_off = False; pme = False; DP = False
    SS = 0                  # sense switches as skip-test bits ('20 SS1 .. '02 SS4)
    halted = True; reason = ""; start_held = False; start_release = 0
    start_req = False       # START pressed while running: latched until taken (choice)
    unprot = not cfg.protect_keyin
    skip_ok = cfg.idle_skip
    size = len(M); pmask = size - 1
    jkeep = 0o140000
    big = size > 0o40000
    xmask = pmask & 0o37777
    tables = {}
    T = None
    div_base = model.div_extra - USUAL_DIV_STEPS    # DIV: fetch + this + the steps
    fx = 0                  # I/O that acts on a device (OCP, INA/OTA taken, SMK, OTK)
    loop_seen = -1          # count_loop: the IRS of a delay loop seen once this run
    # wait_loop: the I/O that did not skip (wl_hit), and the state after the last time
    wl_hit = -1; wl_p = -1; wl_st = None; wl_snap = None; wl_cyc = 0; wl_ic = 0
    wl_gen = None; wl_cool = 0; wl_wait = 0
    waited = 0              # half-cycles wait_loop skipped: idle, waiting for a device
    # blocks (emulator/blocks.py), translated for each mode (extended or not, double
    # precision or not): BT[address] is the block starting there, None for
    # "interpret", unk for "not looked at yet".  A block's id is its start + size x
    # the mode's number (0-3, MODE_NO); CF[address]
    # is set for every word a block was translated from; BE[id] the run (EP) in which
    # its words were last checked, as a word may be changed from outside between runs
    # (BE is made with the first block: a 4 x size list that most short runs never
    # need, and that the cyclic collector would walk at each collection it is in)
    use_blocks = cfg.blocks
    BT = None; NOBLK = None
    MODES = [(e, d) for e in (False, True) for d in (False, True)]
    BT_OF = {}                      # (EXT, DP) -> block table
    MACH = {md: BLK.Machine(pmask, big, md[0], md[1], size * i) for i, md in enumerate(MODES)}
    CF = bytearray(size); WR = bytearray(size); BE = None; EP = 0
    heat = bytearray(4 * size)
    spans = {}; bwords = {}; cover = {}
    # (mode, where the start is in its sector, the words it saw...) -> what
    # blocks.translate made of them (the same at any place: blocks.place), for every
    # machine of this model, memory size and illegal-word policy in the process
    translated = _TRANSLATED.setdefault((model.name, size, cfg.illegal), {})
    ilog = None             # a list: (half-cycle, P) of every interrupt taken, for tests

    # ---------------------------------------------------------------- addressing
    def EA(w):
        """Effective address and the extra half-cycles of its indirect levels."""
        n = 0
        y = w & 0o777
        if w & 0o1000:
            y |= (P - 1) & 0o77000
        if EXT:
            f = w & 0x8000
            while f:
                y = M[y & pmask]; n += INDIRECT
                f = y & 0x8000
                y &= 0o77777
                if n > 2000:
                    return loop_stop(y, n)
            if w & 0x4000:
                y = (y + M[0]) & 0o77777
            return y & pmask, n
        if big:
            y |= (P - 1) & 0o40000
        if w & 0x4000:
            y = (y & 0o40000) | ((y + M[0]) & 0o37777)
        f = w & 0x8000
        while f:
            iw = M[y & pmask]; n += INDIRECT
            y = (y & 0o40000) | ((iw + (M[0] if iw & 0x4000 else 0)) & 0o37777)
            f = iw & 0x8000
            if n > 2000:
                return loop_stop(y, n)
        return y & pmask, n

    def write_low(ea, v):
        """A store, taking care of the addresses whose low 14 bits are below '20:
        X, the key-in loader, and in a 32K machine in non-extended mode the X
        location of the upper bank.  Hot paths inline the common case."""
        if ea & 0o37760:
            M[ea] = v
            if CF[ea]:
                inval(ea)
        elif ea == 0:
            M[0] = v
        elif ea < 16:
            if unprot:
                M[ea] = v
        else:
            M[ea] = v
            if ea == 0o40000 and not EXT:
                M[0] = v           # X shadows location 0 of the bank (SIMH, AW)

    def loop_stop(y, n):
        nonlocal halted, reason, stop
        halted = True; stop = 0
        reason = f"indirect address loop at {(P - 1) & pmask:06o}"
        return y & pmask, n

    # ------------------------------------------------------------ arithmetic aids
    def divide(m):
        nonlocal A, B, C, SC
        A, B, C, steps = hsa_divide(A, B, m)
        SC = B & 0o77           # the hardware's E register ends holding B
        return div_base + steps

    def dpadd(ea, sign):
        nonlocal A, B, C, SC
        SC = A & 0o77
        hi = M[ea & ~1]; lo = M[ea | 1]
        x = ((hi - ((hi & 0x8000) << 1)) << 15) | (lo & 0x7FFF)
        acc = ((A - ((A & 0x8000) << 1)) << 15) | (B & 0x7FFF)
        r = acc + sign * x
        C = 1 if (r >= (1 << 30) or r < -(1 << 30)) else 0
        A = (r >> 15) & 0xFFFF; B = r & 0x7FFF

    # --- BEGIN GENERATED by tools/gen_core.py (python3 -m tools.gen_core); do not edit
    def fact_JMP():
        def mk_JMP_z(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = addr
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_c(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = ((P - 1) & 0o77000) | addr
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_xz(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = (addr + M[0]) & xmask
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_xc(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_iz(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2 + n
            return h

        def mk_JMP_ic(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2 + n
            return h

        def mk_JMP_bz(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = ((P - 1) & 0o40000) | addr
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_bxz(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_bxc(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2
            return h

        def mk_JMP_biz(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2 + n
            return h

        def mk_JMP_bic(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2 + n
            return h

        def mk_JMP_g(w, addr):
            def h():
                nonlocal P
                P_at = P - 1
                ea, n = EA(w)
                P = ea
                if ea == P_at and skip_ok:
                    span = stop - cyc
                    if span > 2:
                        ic[0] += (span - 1) // 2
                        return -(-span // 2) * 2
                return 2 + n
            return h
        return {
            "z": mk_JMP_z,
            "c": mk_JMP_c,
            "xz": mk_JMP_xz,
            "xc": mk_JMP_xc,
            "iz": mk_JMP_iz,
            "ic": mk_JMP_ic,
            "bz": mk_JMP_bz,
            "bxz": mk_JMP_bxz,
            "bxc": mk_JMP_bxc,
            "biz": mk_JMP_biz,
            "bic": mk_JMP_bic,
            "g": mk_JMP_g,
        }

    def fact_LDA():
        def mk_LDA_z(w, addr):
            def h():
                nonlocal A
                ea = addr
                A = M[ea]
                return 4
            return h

        def mk_LDA_c(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o77000) | addr
                A = M[ea]
                return 4
            return h

        def mk_LDA_xz(w, addr):
            def h():
                nonlocal A
                ea = (addr + M[0]) & xmask
                A = M[ea]
                return 4
            return h

        def mk_LDA_xc(w, addr):
            def h():
                nonlocal A
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                A = M[ea]
                return 4
            return h

        def mk_LDA_iz(w, addr):
            def h():
                nonlocal A
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                A = M[ea]
                return 4 + n
            return h

        def mk_LDA_ic(w, addr):
            def h():
                nonlocal A
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                A = M[ea]
                return 4 + n
            return h

        def mk_LDA_bz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | addr
                A = M[ea]
                return 4
            return h

        def mk_LDA_bxz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                A = M[ea]
                return 4
            return h

        def mk_LDA_bxc(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                A = M[ea]
                return 4
            return h

        def mk_LDA_biz(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                A = M[ea]
                return 4 + n
            return h

        def mk_LDA_bic(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                A = M[ea]
                return 4 + n
            return h

        def mk_LDA_g(w, addr):
            def h():
                nonlocal A
                ea, n = EA(w)
                A = M[ea]
                return 4 + n
            return h
        return {
            "z": mk_LDA_z,
            "c": mk_LDA_c,
            "xz": mk_LDA_xz,
            "xc": mk_LDA_xc,
            "iz": mk_LDA_iz,
            "ic": mk_LDA_ic,
            "bz": mk_LDA_bz,
            "bxz": mk_LDA_bxz,
            "bxc": mk_LDA_bxc,
            "biz": mk_LDA_biz,
            "bic": mk_LDA_bic,
            "g": mk_LDA_g,
        }

    def fact_DLD():
        def mk_DLD_z(w, addr):
            def h():
                nonlocal A, B, SC
                ea = addr
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_c(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((P - 1) & 0o77000) | addr
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_xz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = (addr + M[0]) & xmask
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_xc(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_iz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6 + n
            return h

        def mk_DLD_ic(w, addr):
            def h():
                nonlocal A, B, SC
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6 + n
            return h

        def mk_DLD_bz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((P - 1) & 0o40000) | addr
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_bxz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_bxc(w, addr):
            def h():
                nonlocal A, B, SC
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6
            return h

        def mk_DLD_biz(w, addr):
            def h():
                nonlocal A, B, SC
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6 + n
            return h

        def mk_DLD_bic(w, addr):
            def h():
                nonlocal A, B, SC
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6 + n
            return h

        def mk_DLD_g(w, addr):
            def h():
                nonlocal A, B, SC
                ea, n = EA(w)
                SC = A & 0o77
                A = M[ea & ~1]
                B = M[ea | 1]
                return 6 + n
            return h
        return {
            "z": mk_DLD_z,
            "c": mk_DLD_c,
            "xz": mk_DLD_xz,
            "xc": mk_DLD_xc,
            "iz": mk_DLD_iz,
            "ic": mk_DLD_ic,
            "bz": mk_DLD_bz,
            "bxz": mk_DLD_bxz,
            "bxc": mk_DLD_bxc,
            "biz": mk_DLD_biz,
            "bic": mk_DLD_bic,
            "g": mk_DLD_g,
        }

    def fact_ANA():
        def mk_ANA_z(w, addr):
            def h():
                nonlocal A
                ea = addr
                A &= M[ea]
                return 4
            return h

        def mk_ANA_c(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o77000) | addr
                A &= M[ea]
                return 4
            return h

        def mk_ANA_xz(w, addr):
            def h():
                nonlocal A
                ea = (addr + M[0]) & xmask
                A &= M[ea]
                return 4
            return h

        def mk_ANA_xc(w, addr):
            def h():
                nonlocal A
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                A &= M[ea]
                return 4
            return h

        def mk_ANA_iz(w, addr):
            def h():
                nonlocal A
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                A &= M[ea]
                return 4 + n
            return h

        def mk_ANA_ic(w, addr):
            def h():
                nonlocal A
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                A &= M[ea]
                return 4 + n
            return h

        def mk_ANA_bz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | addr
                A &= M[ea]
                return 4
            return h

        def mk_ANA_bxz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                A &= M[ea]
                return 4
            return h

        def mk_ANA_bxc(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                A &= M[ea]
                return 4
            return h

        def mk_ANA_biz(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                A &= M[ea]
                return 4 + n
            return h

        def mk_ANA_bic(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                A &= M[ea]
                return 4 + n
            return h

        def mk_ANA_g(w, addr):
            def h():
                nonlocal A
                ea, n = EA(w)
                A &= M[ea]
                return 4 + n
            return h
        return {
            "z": mk_ANA_z,
            "c": mk_ANA_c,
            "xz": mk_ANA_xz,
            "xc": mk_ANA_xc,
            "iz": mk_ANA_iz,
            "ic": mk_ANA_ic,
            "bz": mk_ANA_bz,
            "bxz": mk_ANA_bxz,
            "bxc": mk_ANA_bxc,
            "biz": mk_ANA_biz,
            "bic": mk_ANA_bic,
            "g": mk_ANA_g,
        }

    def fact_STA():
        def mk_STA_z(w, addr):
            def h():
                ea = addr
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_c(w, addr):
            def h():
                ea = ((P - 1) & 0o77000) | addr
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_xz(w, addr):
            def h():
                ea = (addr + M[0]) & xmask
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_xc(w, addr):
            def h():
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_iz(w, addr):
            def h():
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4 + n
            return h

        def mk_STA_ic(w, addr):
            def h():
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4 + n
            return h

        def mk_STA_bz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | addr
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_bxz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_bxc(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4
            return h

        def mk_STA_biz(w, addr):
            def h():
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4 + n
            return h

        def mk_STA_bic(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4 + n
            return h

        def mk_STA_g(w, addr):
            def h():
                ea, n = EA(w)
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                return 4 + n
            return h
        return {
            "z": mk_STA_z,
            "c": mk_STA_c,
            "xz": mk_STA_xz,
            "xc": mk_STA_xc,
            "iz": mk_STA_iz,
            "ic": mk_STA_ic,
            "bz": mk_STA_bz,
            "bxz": mk_STA_bxz,
            "bxc": mk_STA_bxc,
            "biz": mk_STA_biz,
            "bic": mk_STA_bic,
            "g": mk_STA_g,
        }

    def fact_DST():
        def mk_DST_z(w, addr):
            def h():
                nonlocal SC
                ea = addr
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_c(w, addr):
            def h():
                nonlocal SC
                ea = ((P - 1) & 0o77000) | addr
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_xz(w, addr):
            def h():
                nonlocal SC
                ea = (addr + M[0]) & xmask
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_xc(w, addr):
            def h():
                nonlocal SC
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_iz(w, addr):
            def h():
                nonlocal SC
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6 + n
            return h

        def mk_DST_ic(w, addr):
            def h():
                nonlocal SC
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6 + n
            return h

        def mk_DST_bz(w, addr):
            def h():
                nonlocal SC
                ea = ((P - 1) & 0o40000) | addr
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_bxz(w, addr):
            def h():
                nonlocal SC
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_bxc(w, addr):
            def h():
                nonlocal SC
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6
            return h

        def mk_DST_biz(w, addr):
            def h():
                nonlocal SC
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6 + n
            return h

        def mk_DST_bic(w, addr):
            def h():
                nonlocal SC
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6 + n
            return h

        def mk_DST_g(w, addr):
            def h():
                nonlocal SC
                ea, n = EA(w)
                SC = A & 0o77
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                ea |= 1
                if ea & 0o37760:
                    M[ea] = B
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, B)
                return 6 + n
            return h
        return {
            "z": mk_DST_z,
            "c": mk_DST_c,
            "xz": mk_DST_xz,
            "xc": mk_DST_xc,
            "iz": mk_DST_iz,
            "ic": mk_DST_ic,
            "bz": mk_DST_bz,
            "bxz": mk_DST_bxz,
            "bxc": mk_DST_bxc,
            "biz": mk_DST_biz,
            "bic": mk_DST_bic,
            "g": mk_DST_g,
        }

    def fact_ERA():
        def mk_ERA_z(w, addr):
            def h():
                nonlocal A
                ea = addr
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_c(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o77000) | addr
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_xz(w, addr):
            def h():
                nonlocal A
                ea = (addr + M[0]) & xmask
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_xc(w, addr):
            def h():
                nonlocal A
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_iz(w, addr):
            def h():
                nonlocal A
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                A ^= M[ea]
                return 4 + n
            return h

        def mk_ERA_ic(w, addr):
            def h():
                nonlocal A
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                A ^= M[ea]
                return 4 + n
            return h

        def mk_ERA_bz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | addr
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_bxz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_bxc(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                A ^= M[ea]
                return 4
            return h

        def mk_ERA_biz(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                A ^= M[ea]
                return 4 + n
            return h

        def mk_ERA_bic(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                A ^= M[ea]
                return 4 + n
            return h

        def mk_ERA_g(w, addr):
            def h():
                nonlocal A
                ea, n = EA(w)
                A ^= M[ea]
                return 4 + n
            return h
        return {
            "z": mk_ERA_z,
            "c": mk_ERA_c,
            "xz": mk_ERA_xz,
            "xc": mk_ERA_xc,
            "iz": mk_ERA_iz,
            "ic": mk_ERA_ic,
            "bz": mk_ERA_bz,
            "bxz": mk_ERA_bxz,
            "bxc": mk_ERA_bxc,
            "biz": mk_ERA_biz,
            "bic": mk_ERA_bic,
            "g": mk_ERA_g,
        }

    def fact_ADD():
        def mk_ADD_z(w, addr):
            def h():
                nonlocal A, C
                ea = addr
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_c(w, addr):
            def h():
                nonlocal A, C
                ea = ((P - 1) & 0o77000) | addr
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_xz(w, addr):
            def h():
                nonlocal A, C
                ea = (addr + M[0]) & xmask
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_xc(w, addr):
            def h():
                nonlocal A, C
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_iz(w, addr):
            def h():
                nonlocal A, C
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_ADD_ic(w, addr):
            def h():
                nonlocal A, C
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_ADD_bz(w, addr):
            def h():
                nonlocal A, C
                ea = ((P - 1) & 0o40000) | addr
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_bxz(w, addr):
            def h():
                nonlocal A, C
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_bxc(w, addr):
            def h():
                nonlocal A, C
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_ADD_biz(w, addr):
            def h():
                nonlocal A, C
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_ADD_bic(w, addr):
            def h():
                nonlocal A, C
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_ADD_g(w, addr):
            def h():
                nonlocal A, C
                ea, n = EA(w)
                m = M[ea]
                r = A + m
                C = (((A ^ r) & (m ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h
        return {
            "z": mk_ADD_z,
            "c": mk_ADD_c,
            "xz": mk_ADD_xz,
            "xc": mk_ADD_xc,
            "iz": mk_ADD_iz,
            "ic": mk_ADD_ic,
            "bz": mk_ADD_bz,
            "bxz": mk_ADD_bxz,
            "bxc": mk_ADD_bxc,
            "biz": mk_ADD_biz,
            "bic": mk_ADD_bic,
            "g": mk_ADD_g,
        }

    def fact_DAD():
        def mk_DAD_z(w, addr):
            def h():
                ea = addr
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_c(w, addr):
            def h():
                ea = ((P - 1) & 0o77000) | addr
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_xz(w, addr):
            def h():
                ea = (addr + M[0]) & xmask
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_xc(w, addr):
            def h():
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_iz(w, addr):
            def h():
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                dpadd(ea, 1)
                return 6 + n
            return h

        def mk_DAD_ic(w, addr):
            def h():
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                dpadd(ea, 1)
                return 6 + n
            return h

        def mk_DAD_bz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | addr
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_bxz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_bxc(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                dpadd(ea, 1)
                return 6
            return h

        def mk_DAD_biz(w, addr):
            def h():
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                dpadd(ea, 1)
                return 6 + n
            return h

        def mk_DAD_bic(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                dpadd(ea, 1)
                return 6 + n
            return h

        def mk_DAD_g(w, addr):
            def h():
                ea, n = EA(w)
                dpadd(ea, 1)
                return 6 + n
            return h
        return {
            "z": mk_DAD_z,
            "c": mk_DAD_c,
            "xz": mk_DAD_xz,
            "xc": mk_DAD_xc,
            "iz": mk_DAD_iz,
            "ic": mk_DAD_ic,
            "bz": mk_DAD_bz,
            "bxz": mk_DAD_bxz,
            "bxc": mk_DAD_bxc,
            "biz": mk_DAD_biz,
            "bic": mk_DAD_bic,
            "g": mk_DAD_g,
        }

    def fact_SUB():
        def mk_SUB_z(w, addr):
            def h():
                nonlocal A, C
                ea = addr
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_c(w, addr):
            def h():
                nonlocal A, C
                ea = ((P - 1) & 0o77000) | addr
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_xz(w, addr):
            def h():
                nonlocal A, C
                ea = (addr + M[0]) & xmask
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_xc(w, addr):
            def h():
                nonlocal A, C
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_iz(w, addr):
            def h():
                nonlocal A, C
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_SUB_ic(w, addr):
            def h():
                nonlocal A, C
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_SUB_bz(w, addr):
            def h():
                nonlocal A, C
                ea = ((P - 1) & 0o40000) | addr
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_bxz(w, addr):
            def h():
                nonlocal A, C
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_bxc(w, addr):
            def h():
                nonlocal A, C
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4
            return h

        def mk_SUB_biz(w, addr):
            def h():
                nonlocal A, C
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_SUB_bic(w, addr):
            def h():
                nonlocal A, C
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h

        def mk_SUB_g(w, addr):
            def h():
                nonlocal A, C
                ea, n = EA(w)
                m = M[ea]
                r = A - m
                C = (((A ^ m) & (A ^ r)) >> 15) & 1
                A = r & 0xFFFF
                return 4 + n
            return h
        return {
            "z": mk_SUB_z,
            "c": mk_SUB_c,
            "xz": mk_SUB_xz,
            "xc": mk_SUB_xc,
            "iz": mk_SUB_iz,
            "ic": mk_SUB_ic,
            "bz": mk_SUB_bz,
            "bxz": mk_SUB_bxz,
            "bxc": mk_SUB_bxc,
            "biz": mk_SUB_biz,
            "bic": mk_SUB_bic,
            "g": mk_SUB_g,
        }

    def fact_DSB():
        def mk_DSB_z(w, addr):
            def h():
                ea = addr
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_c(w, addr):
            def h():
                ea = ((P - 1) & 0o77000) | addr
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_xz(w, addr):
            def h():
                ea = (addr + M[0]) & xmask
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_xc(w, addr):
            def h():
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_iz(w, addr):
            def h():
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                dpadd(ea, -1)
                return 6 + n
            return h

        def mk_DSB_ic(w, addr):
            def h():
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                dpadd(ea, -1)
                return 6 + n
            return h

        def mk_DSB_bz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | addr
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_bxz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_bxc(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                dpadd(ea, -1)
                return 6
            return h

        def mk_DSB_biz(w, addr):
            def h():
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                dpadd(ea, -1)
                return 6 + n
            return h

        def mk_DSB_bic(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                dpadd(ea, -1)
                return 6 + n
            return h

        def mk_DSB_g(w, addr):
            def h():
                ea, n = EA(w)
                dpadd(ea, -1)
                return 6 + n
            return h
        return {
            "z": mk_DSB_z,
            "c": mk_DSB_c,
            "xz": mk_DSB_xz,
            "xc": mk_DSB_xc,
            "iz": mk_DSB_iz,
            "ic": mk_DSB_ic,
            "bz": mk_DSB_bz,
            "bxz": mk_DSB_bxz,
            "bxc": mk_DSB_bxc,
            "biz": mk_DSB_biz,
            "bic": mk_DSB_bic,
            "g": mk_DSB_g,
        }

    def fact_JST():
        def mk_JST_z(w, addr):
            def h():
                nonlocal P
                ea = addr
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_c(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o77000) | addr
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_xz(w, addr):
            def h():
                nonlocal P
                ea = (addr + M[0]) & xmask
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_xc(w, addr):
            def h():
                nonlocal P
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_iz(w, addr):
            def h():
                nonlocal P
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6 + n
            return h

        def mk_JST_ic(w, addr):
            def h():
                nonlocal P
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6 + n
            return h

        def mk_JST_bz(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o40000) | addr
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_bxz(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_bxc(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6
            return h

        def mk_JST_biz(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6 + n
            return h

        def mk_JST_bic(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6 + n
            return h

        def mk_JST_g(w, addr):
            def h():
                nonlocal P
                ea, n = EA(w)
                if ea & 0o37760:
                    M[ea] = (M[ea] & jkeep) | (P & ~jkeep)
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
                P = (ea + 1) & pmask
                return 6 + n
            return h
        return {
            "z": mk_JST_z,
            "c": mk_JST_c,
            "xz": mk_JST_xz,
            "xc": mk_JST_xc,
            "iz": mk_JST_iz,
            "ic": mk_JST_ic,
            "bz": mk_JST_bz,
            "bxz": mk_JST_bxz,
            "bxc": mk_JST_bxc,
            "biz": mk_JST_biz,
            "bic": mk_JST_bic,
            "g": mk_JST_g,
        }

    def fact_IRS():
        def mk_IRS_z(w, addr):
            def h():
                nonlocal P
                ea = addr
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                elif not (M[P] - P + 1) & 0o777:
                    return count_loop(ea, v, 6)
                return 6
            return h

        def mk_IRS_c(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o77000) | addr
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                elif not (M[P] - P + 1) & 0o777:
                    return count_loop(ea, v, 6)
                return 6
            return h

        def mk_IRS_xz(w, addr):
            def h():
                nonlocal P
                ea = (addr + M[0]) & xmask
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6
            return h

        def mk_IRS_xc(w, addr):
            def h():
                nonlocal P
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6
            return h

        def mk_IRS_iz(w, addr):
            def h():
                nonlocal P
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6 + n
            return h

        def mk_IRS_ic(w, addr):
            def h():
                nonlocal P
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6 + n
            return h

        def mk_IRS_bz(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o40000) | addr
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6
            return h

        def mk_IRS_bxz(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6
            return h

        def mk_IRS_bxc(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6
            return h

        def mk_IRS_biz(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6 + n
            return h

        def mk_IRS_bic(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6 + n
            return h

        def mk_IRS_g(w, addr):
            def h():
                nonlocal P
                ea, n = EA(w)
                v = (M[ea] + 1) & 0xFFFF
                if ea & 0o37760:
                    M[ea] = v
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, v)
                if not v:
                    P = (P + 1) & pmask
                return 6 + n
            return h
        return {
            "z": mk_IRS_z,
            "c": mk_IRS_c,
            "xz": mk_IRS_xz,
            "xc": mk_IRS_xc,
            "iz": mk_IRS_iz,
            "ic": mk_IRS_ic,
            "bz": mk_IRS_bz,
            "bxz": mk_IRS_bxz,
            "bxc": mk_IRS_bxc,
            "biz": mk_IRS_biz,
            "bic": mk_IRS_bic,
            "g": mk_IRS_g,
        }

    def fact_CAS():
        def mk_CAS_z(w, addr):
            def h():
                nonlocal P
                ea = addr
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_c(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o77000) | addr
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_xz(w, addr):
            def h():
                nonlocal P
                ea = (addr + M[0]) & xmask
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_xc(w, addr):
            def h():
                nonlocal P
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_iz(w, addr):
            def h():
                nonlocal P
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6 + n
            return h

        def mk_CAS_ic(w, addr):
            def h():
                nonlocal P
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6 + n
            return h

        def mk_CAS_bz(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o40000) | addr
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_bxz(w, addr):
            def h():
                nonlocal P
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_bxc(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6
            return h

        def mk_CAS_biz(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6 + n
            return h

        def mk_CAS_bic(w, addr):
            def h():
                nonlocal P
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6 + n
            return h

        def mk_CAS_g(w, addr):
            def h():
                nonlocal P
                ea, n = EA(w)
                a = A ^ 0x8000
                m = M[ea] ^ 0x8000
                if a == m:
                    P = (P + 1) & pmask
                elif a < m:
                    P = (P + 2) & pmask
                return 6 + n
            return h
        return {
            "z": mk_CAS_z,
            "c": mk_CAS_c,
            "xz": mk_CAS_xz,
            "xc": mk_CAS_xc,
            "iz": mk_CAS_iz,
            "ic": mk_CAS_ic,
            "bz": mk_CAS_bz,
            "bxz": mk_CAS_bxz,
            "bxc": mk_CAS_bxc,
            "biz": mk_CAS_biz,
            "bic": mk_CAS_bic,
            "g": mk_CAS_g,
        }

    def fact_IMA():
        def mk_IMA_z(w, addr):
            def h():
                nonlocal A
                ea = addr
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_c(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o77000) | addr
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_xz(w, addr):
            def h():
                nonlocal A
                ea = (addr + M[0]) & xmask
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_xc(w, addr):
            def h():
                nonlocal A
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_iz(w, addr):
            def h():
                nonlocal A
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6 + n
            return h

        def mk_IMA_ic(w, addr):
            def h():
                nonlocal A
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6 + n
            return h

        def mk_IMA_bz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | addr
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_bxz(w, addr):
            def h():
                nonlocal A
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_bxc(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6
            return h

        def mk_IMA_biz(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6 + n
            return h

        def mk_IMA_bic(w, addr):
            def h():
                nonlocal A
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6 + n
            return h

        def mk_IMA_g(w, addr):
            def h():
                nonlocal A
                ea, n = EA(w)
                v = M[ea]
                if ea & 0o37760:
                    M[ea] = A
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, A)
                A = v
                return 6 + n
            return h
        return {
            "z": mk_IMA_z,
            "c": mk_IMA_c,
            "xz": mk_IMA_xz,
            "xc": mk_IMA_xc,
            "iz": mk_IMA_iz,
            "ic": mk_IMA_ic,
            "bz": mk_IMA_bz,
            "bxz": mk_IMA_bxz,
            "bxc": mk_IMA_bxc,
            "biz": mk_IMA_biz,
            "bic": mk_IMA_bic,
            "g": mk_IMA_g,
        }

    def fact_MPY():
        def mk_MPY_z(w, addr):
            def h():
                nonlocal A, B, SC
                ea = addr
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_c(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((P - 1) & 0o77000) | addr
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_xz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = (addr + M[0]) & xmask
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_xc(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_iz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11 + n
            return h

        def mk_MPY_ic(w, addr):
            def h():
                nonlocal A, B, SC
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11 + n
            return h

        def mk_MPY_bz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((P - 1) & 0o40000) | addr
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_bxz(w, addr):
            def h():
                nonlocal A, B, SC
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_bxc(w, addr):
            def h():
                nonlocal A, B, SC
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11
            return h

        def mk_MPY_biz(w, addr):
            def h():
                nonlocal A, B, SC
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11 + n
            return h

        def mk_MPY_bic(w, addr):
            def h():
                nonlocal A, B, SC
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11 + n
            return h

        def mk_MPY_g(w, addr):
            def h():
                nonlocal A, B, SC
                ea, n = EA(w)
                a = A - ((A & 0x8000) << 1)
                m = M[ea]
                m -= (m & 0x8000) << 1
                p = a * m
                A = (p >> 15) & 0xFFFF
                B = p & 0x7FFF
                SC = (B << 2) & 0o74
                return 11 + n
            return h
        return {
            "z": mk_MPY_z,
            "c": mk_MPY_c,
            "xz": mk_MPY_xz,
            "xc": mk_MPY_xc,
            "iz": mk_MPY_iz,
            "ic": mk_MPY_ic,
            "bz": mk_MPY_bz,
            "bxz": mk_MPY_bxz,
            "bxc": mk_MPY_bxc,
            "biz": mk_MPY_biz,
            "bic": mk_MPY_bic,
            "g": mk_MPY_g,
        }

    def fact_DIV():
        def mk_DIV_z(w, addr):
            def h():
                ea = addr
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_c(w, addr):
            def h():
                ea = ((P - 1) & 0o77000) | addr
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_xz(w, addr):
            def h():
                ea = (addr + M[0]) & xmask
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_xc(w, addr):
            def h():
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_iz(w, addr):
            def h():
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                extra = divide(M[ea])
                return 2 + n + extra
            return h

        def mk_DIV_ic(w, addr):
            def h():
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                extra = divide(M[ea])
                return 2 + n + extra
            return h

        def mk_DIV_bz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | addr
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_bxz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_bxc(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                extra = divide(M[ea])
                return 2 + extra
            return h

        def mk_DIV_biz(w, addr):
            def h():
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                extra = divide(M[ea])
                return 2 + n + extra
            return h

        def mk_DIV_bic(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                extra = divide(M[ea])
                return 2 + n + extra
            return h

        def mk_DIV_g(w, addr):
            def h():
                ea, n = EA(w)
                extra = divide(M[ea])
                return 2 + n + extra
            return h
        return {
            "z": mk_DIV_z,
            "c": mk_DIV_c,
            "xz": mk_DIV_xz,
            "xc": mk_DIV_xc,
            "iz": mk_DIV_iz,
            "ic": mk_DIV_ic,
            "bz": mk_DIV_bz,
            "bxz": mk_DIV_bxz,
            "bxc": mk_DIV_bxc,
            "biz": mk_DIV_biz,
            "bic": mk_DIV_bic,
            "g": mk_DIV_g,
        }

    def fact_STX():
        def mk_STX_z(w, addr):
            def h():
                ea = addr
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_c(w, addr):
            def h():
                ea = ((P - 1) & 0o77000) | addr
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_xz(w, addr):
            def h():
                ea = (addr + M[0]) & xmask
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_xc(w, addr):
            def h():
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_iz(w, addr):
            def h():
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4 + n
            return h

        def mk_STX_ic(w, addr):
            def h():
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4 + n
            return h

        def mk_STX_bz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | addr
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_bxz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_bxc(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4
            return h

        def mk_STX_biz(w, addr):
            def h():
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4 + n
            return h

        def mk_STX_bic(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4 + n
            return h

        def mk_STX_g(w, addr):
            def h():
                ea, n = EA(w)
                if ea & 0o37760:
                    M[ea] = M[0]
                    if CF[ea]:
                        inval(ea)
                else:
                    write_low(ea, M[0])
                return 4 + n
            return h
        return {
            "z": mk_STX_z,
            "c": mk_STX_c,
            "xz": mk_STX_xz,
            "xc": mk_STX_xc,
            "iz": mk_STX_iz,
            "ic": mk_STX_ic,
            "bz": mk_STX_bz,
            "bxz": mk_STX_bxz,
            "bxc": mk_STX_bxc,
            "biz": mk_STX_biz,
            "bic": mk_STX_bic,
            "g": mk_STX_g,
        }

    def fact_LDX():
        def mk_LDX_z(w, addr):
            def h():
                ea = addr
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_c(w, addr):
            def h():
                ea = ((P - 1) & 0o77000) | addr
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_xz(w, addr):
            def h():
                ea = (addr + M[0]) & xmask
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_xc(w, addr):
            def h():
                ea = ((((P - 1) & 0o77000) | addr) + M[0]) & xmask
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_iz(w, addr):
            def h():
                ea = M[addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6 + n
            return h

        def mk_LDX_ic(w, addr):
            def h():
                ea = M[((P - 1) & 0o77000) | addr]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (ea + M[0] if ea & 0x4000 else ea) & xmask
                    n = INDIRECT
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6 + n
            return h

        def mk_LDX_bz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | addr
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_bxz(w, addr):
            def h():
                ea = ((P - 1) & 0o40000) | ((addr + M[0]) & 0o37777)
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_bxc(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = (y & 0o40000) | ((y + M[0]) & 0o37777)
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6
            return h

        def mk_LDX_biz(w, addr):
            def h():
                y = ((P - 1) & 0o40000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6 + n
            return h

        def mk_LDX_bic(w, addr):
            def h():
                y = ((P - 1) & 0o77000) | addr
                ea = M[y]
                if ea & 0x8000:
                    ea, n = EA(w)
                else:
                    ea = (y & 0o40000) | ((ea + M[0] if ea & 0x4000 else ea) & 0o37777)
                    n = INDIRECT
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6 + n
            return h

        def mk_LDX_g(w, addr):
            def h():
                ea, n = EA(w)
                v = M[ea]
                M[0] = v
                if big and not EXT:
                    M[(P - 1) & 0o40000] = v
                return 6 + n
            return h
        return {
            "z": mk_LDX_z,
            "c": mk_LDX_c,
            "xz": mk_LDX_xz,
            "xc": mk_LDX_xc,
            "iz": mk_LDX_iz,
            "ic": mk_LDX_ic,
            "bz": mk_LDX_bz,
            "bxz": mk_LDX_bxz,
            "bxc": mk_LDX_bxc,
            "biz": mk_LDX_biz,
            "bic": mk_LDX_bic,
            "g": mk_LDX_g,
        }

    FACT_OF = {
        "JMP": fact_JMP,
        "LDA": fact_LDA,
        "DLD": fact_DLD,
        "ANA": fact_ANA,
        "STA": fact_STA,
        "DST": fact_DST,
        "ERA": fact_ERA,
        "ADD": fact_ADD,
        "DAD": fact_DAD,
        "SUB": fact_SUB,
        "DSB": fact_DSB,
        "JST": fact_JST,
        "IRS": fact_IRS,
        "CAS": fact_CAS,
        "IMA": fact_IMA,
        "MPY": fact_MPY,
        "DIV": fact_DIV,
        "STX": fact_STX,
        "LDX": fact_LDX,
    }
    DP_OF = {"LDA": "DLD", "STA": "DST", "ADD": "DAD", "SUB": "DSB"}
    # --- END GENERATED

    # ------------------------------------------------------- memory reference decode
    FACT = {}               # instruction name -> its factories by mode (FACT_OF)

    def decode_mr(w, op):
        name, extra = ISA.MR[op]
        if op == 0o15:
            if not model.full_516:
                return illegal(w)
            if w & 0x4000:              # the tag bit is part of the opcode
                name, w = "LDX", w & ~0x4000
        elif name in ("MPY", "DIV") and not model.has_hsa:
            return illegal(w)
        if DP and name in DP_OF:
            name = DP_OF[name]
        cur = w & 0o1000
        if big and not EXT:
            if w & 0x8000:
                mode = "g" if w & 0x4000 else "bic" if cur else "biz"
            elif w & 0x4000:
                mode = "bxc" if cur else "bxz"
            else:
                mode = "c" if cur else "bz"
        elif w & 0x8000 and not (w & 0x4000 or EXT):
            mode = "ic" if w & 0o1000 else "iz"
        elif w & 0x8000:
            mode = "g"
        elif w & 0x4000:
            mode = "xc" if w & 0o1000 else "xz"
        else:
            mode = "c" if w & 0o1000 else "z"
        fs = FACT.get(name)
        if fs is None:                  # this instruction's first decode
            fs = FACT[name] = FACT_OF[name]()
        h = fs[mode](w, (w & 0o777) & pmask)
        h.mr = name             # for classify()
        return h

    # ------------------------------------------------------------- generic B
    def g_hlt(cost=B_COST["HLT"]):
        nonlocal halted, stop, reason
        halted = True; stop = 0; reason = "HLT"
        return cost
    def g_enb(cost=B_COST["ENB"]):
        nonlocal enb, stop
        enb = 1; stop = 0
        return cost
    def g_inh(cost=B_COST["INH"]):
        nonlocal PI, enb
        PI = False; enb = 0
        return cost
    def g_iab(cost=B_COST["IAB"]):
        nonlocal A, B, SC
        SC = B & 0o77           # B passes through the E (shift count) register
        A, B = B, A
        return cost
    def g_sca(cost=B_COST["SCA"]):
        nonlocal A
        A = SC & 0o77
        return cost
    def g_ink(cost=B_COST["INK"]):
        nonlocal A
        A = (C << 15) | (int(DP) << 14) | (int(pme) << 13) | (SC & 0o77)
        return cost
    def g_nrm(cost=B_COST["NRM"]):
        nonlocal A, B, SC
        n = 0
        while n < 32 and ((A >> 15) & 1) == ((A >> 14) & 1):
            A = ((A << 1) & 0xFFFF) | ((B >> 14) & 1)
            B = (B & 0x8000) | ((B << 1) & 0x7FFF)
            n += 1
        SC = 0 if n >= 32 else n
        return cost + n * ISA.NRM_PER_PLACE
    def g_dbl(cost=B_COST["DBL"]):
        nonlocal DP, T, BT, xmask       # (retable(), written in: AB16 and O16 switch often)
        DP = True
        T, BT, xmask = tables.get((EXT, True, ext_off)) or new_mode()
        return cost
    def g_sgl(cost=B_COST["SGL"]):
        nonlocal DP, T, BT, xmask
        DP = False
        T, BT, xmask = tables.get((EXT, False, ext_off)) or new_mode()
        return cost
    def g_exa(cost=B_COST["EXA"]):
        nonlocal EXT, ext_off, jkeep
        EXT = True; ext_off = False; jkeep = 0o100000; retable()
        return cost
    def g_dxa(cost=B_COST["DXA"]):
        nonlocal ext_off
        ext_off = True          # takes effect at the next JMP (see JMP wrapper)
        retable()
        return cost
    def g_nop(cost=ISA.FETCH):     # generic B codes the 516 ignores; RMP
        return cost
    def g_erm():                # memory lockout not modelled: ENB semantics
        return g_enb()

    GEN_B = {"HLT": g_hlt, "ENB": g_enb, "INH": g_inh, "IAB": g_iab, "SCA": g_sca,
             "INK": g_ink, "NRM": g_nrm, "DBL": g_dbl, "SGL": g_sgl, "EXA": g_exa,
             "DXA": g_dxa, "RMP": g_nop, "ERM": g_erm}

    def decode_generic_b(w):
        if w in ISA.GENERIC_B:
            name = ISA.GENERIC_B[w][0]
            if name in ISA.NOT_ON_116 and not model.full_516:
                return illegal(w)
            if name in ("SCA", "NRM") and not model.has_hsa:
                return illegal(w)
            if name in ("EXA", "DXA") and not model.has_ext:
                return illegal(w)
            return GEN_B[name]
        if w in ISA.HLT_ALIASES and model.full_516:
            return g_hlt
        return illegal(w) if not model.full_516 else g_nop

    # ------------------------------------------------------------- generic A
    def decode_generic_a(w):
        name = ISA.GENERIC_A.get(w) or ISA.GENERIC_A.get(w ^ 0o1000)
        if name is not None and not model.full_516:
            if name in ISA.NOT_ON_116:
                return illegal(w)
            return OPR[name]
        if name is not None and name != "CCA":
            return OPR[name]
        if not model.full_516:
            return illegal(w)
        return mk_gate(w)

    def o_chs(cost=OPR_COST):
        nonlocal A; A ^= 0x8000; return cost
    def o_cra(cost=OPR_COST):
        nonlocal A; A = 0; return cost
    def o_ssp(cost=OPR_COST):
        nonlocal A; A &= 0x7FFF; return cost
    def o_rcb(cost=OPR_COST):
        nonlocal C; C = 0; return cost
    def o_cca(cost=OPR_COST):    # DDP-116: clear C and A (choice, see docs)
        nonlocal A, C; A = 0; C = 0; return cost
    def o_csa(cost=OPR_COST):
        nonlocal A, C; C = A >> 15; A &= 0x7FFF; return cost
    def o_cma(cost=OPR_COST):
        nonlocal A; A ^= 0xFFFF; return cost
    def o_tca(cost=OPR_COST + ISA.TWO_PASS):
        nonlocal A; A = (-A) & 0xFFFF; return cost
    def o_ssm(cost=OPR_COST):
        nonlocal A; A |= 0x8000; return cost
    def o_scb(cost=OPR_COST):
        nonlocal C; C = 1; return cost
    def o_car(cost=OPR_COST):
        nonlocal A; A &= 0o177400; return cost
    def o_cal(cost=OPR_COST):
        nonlocal A; A &= 0o377; return cost
    def o_icl(cost=OPR_COST):
        nonlocal A; A >>= 8; return cost
    def o_aoa(cost=OPR_COST):
        nonlocal A, C
        C = 1 if A == 0x7FFF else 0
        A = (A + 1) & 0xFFFF; return cost
    def o_aca(cost=OPR_COST):
        nonlocal A, C
        c = C
        C = 1 if (A == 0x7FFF and c) else 0
        A = (A + c) & 0xFFFF; return cost
    def o_icr(cost=OPR_COST):
        nonlocal A; A = (A << 8) & 0xFF00; return cost
    def o_ica(cost=OPR_COST):
        nonlocal A; A = ((A << 8) | (A >> 8)) & 0xFFFF; return cost

    OPR = {"CHS": o_chs, "CRA": o_cra, "SSP": o_ssp, "RCB": o_rcb, "CCA": o_cca,
           "CSA": o_csa, "CMA": o_cma, "TCA": o_tca, "SSM": o_ssm, "SCB": o_scb,
           "CAR": o_car, "CAL": o_cal, "ICL": o_icl, "AOA": o_aoa, "ACA": o_aca,
           "ICR": o_icr, "ICA": o_ica}

    def mk_gate(w):
        """Undefined operate codes on the 516/316: the H316 gate equations."""
        m = lambda k: (w >> (16 - k)) & 1
        m8, m9, m10, m11, m12, m13, m14, m15, m16 = (m(k) for k in range(8, 17))
        jamkn = m12 | m16
        easbm = m9 | m11
        eastl = jamkn | easbm
        setaz = m8 & m15
        clatr = m11 | m15 | m16
        cla1r = m10 | m14
        edahs = (m11 & m14) | m15 | m16
        edals = (m11 & m13) | m15 | m16
        etahs = m9 & m11
        etals = m10 & m11
        eda1r = (m8 & m10) | m14
        cbitl = m9 & (1 - m11)
        cbite = m8 & m9
        cbitg = m10 & m12
        def h():
            nonlocal A, C
            eiki7 = 1 if (m15 and (C or not m13)) else 0
            aleg = A if eastl else 0
            bleg = 0 if easbm else 0xFFFF
            jam = jamkn
            if jam:
                D = aleg ^ bleg
            else:
                D = (aleg + bleg + eiki7) & 0xFFFF
            ax = A
            if setaz:
                ax = D; aleg = D; bleg = 0; jam = 0
                D = (aleg + eiki7) & 0xFFFF
            if clatr: ax = 0
            if cla1r: ax &= 0x7FFF
            if edahs: ax |= D & 0o177400
            if edals: ax |= D & 0o377
            if etahs: ax |= (D << 8) & 0o177400
            if etals: ax |= (D >> 8) & 0o377
            if eda1r: ax |= D & 0x8000
            if cbitl:
                C = 1 if (not jam and ((bleg and not eiki7 and D == 0o77777) or
                                       (not bleg and eiki7 and D == 0o100000))) else 0
            if cbite or (cbitg and D & 0x8000):
                C = 1
            A = ax
            return OPR_COST + ISA.TWO_PASS if setaz else OPR_COST
        h.cost = OPR_COST + ISA.TWO_PASS if setaz else OPR_COST
        return h

    # ------------------------------------------------------------- shifts
    def decode_shift(w):
        fn = (w >> 6) & 0o17
        name, long_, rot, arith, left = ISA.SHIFTS[fn]
        n = ISA.shift_count(w)
        cost = ISA.FETCH + ISA.SHIFT_EXTRA + n * ISA.SHIFT_PER_PLACE
        if not model.full_516 and "/" in name:
            return illegal(w)
        def shifted(A, B, C):
            """(A, B, C) after the shift, place by place as the hardware does it."""
            if long_:
                if arith and not rot:
                    # 31-bit A,B (B bit 1 not involved)
                    v = (A << 15) | (B & 0x7FFF); b1 = B & 0x8000
                    if left:
                        c = 0; s = A >> 15
                        for _ in range(n):
                            v = (v << 1) & 0x7FFFFFFF
                            if (v >> 30) != s: c = 1
                    else:
                        sign = A >> 15; c = C
                        for _ in range(n):
                            c = v & 1; v = (v >> 1) | (sign << 30)
                    return (v >> 15) & 0xFFFF, b1 | (v & 0x7FFF), c
                v = (A << 16) | B; width = 32; top = 1 << 31
            else:
                v = A; width = 16; top = 0x8000
            allm = (1 << width) - 1
            c = C
            if left:
                if arith and not rot:
                    c = 0
                    for _ in range(n):
                        nv = (v << 1) & allm
                        if (nv ^ v) & top: c = 1
                        v = nv
                elif rot and not arith:
                    for _ in range(n):
                        c = 1 if v & top else 0
                        v = ((v << 1) & allm) | c
                elif arith and rot:      # ALS/LLS variant: bit out re-enters, C overflow
                    c = 0
                    for _ in range(n):
                        out = 1 if v & top else 0
                        nv = ((v << 1) & allm) | out
                        if (nv ^ v) & top: c = 1
                        v = nv
                else:
                    for _ in range(n):
                        c = 1 if v & top else 0
                        v = (v << 1) & allm
            else:
                for _ in range(n):
                    out = v & 1
                    if rot and not arith:
                        v = (v >> 1) | (out << (width - 1))
                    elif arith and not rot:
                        v = (v >> 1) | (v & top)
                    elif arith and rot:  # ARS/LRS variant: bit out ORed into bit 1
                        v = (v >> 1) | (v & top) | (out << (width - 1))
                    else:
                        v >>= 1
                    c = out
            if long_:
                return v >> 16, v & 0xFFFF, c
            return v, B, c
        # a shift is a pure function of A (A and B for the long ones) and C: the
        # results are remembered (a word's shifts see few distinct operands)
        memo = {}

        def miss(k):            # k: A, B (long shifts only) and C, as the h below pack them
            r = shifted(k >> 17, (k >> 1) & 0xFFFF, k & 1) if long_ else shifted(k >> 1, 0, k & 1)
            if len(memo) < SHIFT_MEMO:
                memo[k] = r
            return r
        if long_:
            def h():
                nonlocal A, B, C, SC
                k = (A << 17) | (B << 1) | C
                A, B, C = memo.get(k) or miss(k)
                SC = B & 0o77           # shifts leave B's low bits in SC (AW, schematics)
                return cost
        else:
            def h():
                nonlocal A, C, SC
                k = (A << 1) | C
                A, _, C = memo.get(k) or miss(k)
                SC = B & 0o77
                return cost
        h.cost = cost
        return h

    # ------------------------------------------------------------- skips
    def decode_skip(w):
        rev = w & 0o1000
        bits = w & 0o777
        def cond():
            return ((bits & 0o400 and A & 0x8000) or (bits & 0o100 and A & 1) or
                    (bits & 0o040 and A) or (bits & SS) or (bits & 0o001 and C) or
                    (bits & 0o200 and False))
        if rev:
            def h():
                nonlocal P
                if cond():
                    P = (P + 1) & pmask
                return SKIP_COST
        else:
            def h():
                nonlocal P
                if not cond():
                    P = (P + 1) & pmask
                return SKIP_COST
        return h

    # ------------------------------------------------------------- I/O
    def idle(cost):
        """After an I/O that did not skip: jump over an I/O + JMP *-1 wait loop.

        The loop alternates I/O (cost) and JMP (2); nothing it tests can change
        before the next event, so time advances to the first instruction boundary
        at or after ``stop`` exactly as if every iteration had run.  Any other loop
        behind the I/O is looked at by wait_loop() (the inner loop stops for it)."""
        nonlocal P, wl_hit, wl_wait, stop, waited
        if not skip_ok:
            return cost
        w2 = M[P]
        tgt = (w2 & 0o777) | ((P & 0o77000) if w2 & 0o1000 else 0)
        if w2 & 0o176000 != 0o002000 or tgt != ((P - 1) & pmask):
            if wl_wait:
                wl_wait -= 1
            else:
                wl_hit = (P - 1) & pmask; stop = 0
            return cost
        span = stop - cyc
        period = cost + JMP_COST
        if span <= cost:
            return cost
        k = -(-span // period)                 # next I/O boundary
        j = -(-(span - cost) // period)        # next JMP boundary
        tj = j * period + cost
        if tj < k * period:
            ic[0] += 2 * j
            waited += tj - cost
            return tj
        P = (P - 1) & pmask
        ic[0] += 2 * k - 1
        waited += k * period - cost
        return k * period

    def wait_loop(horizon):
        """A wait loop of any shape: the I/O at ``wl_hit`` did not skip.  If the whole
        machine state (registers, interrupt state, all of memory) is the same as after
        the previous time that I/O did not skip, and nothing happened meanwhile (no
        event scheduled, dispatched or cancelled, no I/O that acts), every further
        turn of the loop is the same turn: whole turns are skipped up to ``horizon``
        (the next event or the run's limit), and the loop runs on from there."""
        nonlocal cyc, wl_hit, wl_p, wl_st, wl_snap, wl_cyc, wl_ic, wl_gen, wl_cool, wl_wait, \
            waited
        here = wl_hit
        wl_hit = -1
        st = (P, A, B, C, SC, PI, enb, mask, SS, EXT, DP, ext_off, start_req, start_held)
        gen = (clock.changes, fx)
        if here == wl_p:
            if st == wl_st and gen == wl_gen and M == wl_snap:
                period = cyc - wl_cyc
                k = (horizon - cyc) // period
                if k > 0:
                    cyc += k * period
                    ic[0] += k * (ic[0] - wl_ic)
                    waited += k * period
                wl_cool = 0
                wl_cyc = cyc; wl_ic = ic[0]
                return
            wl_cool = min(2 * wl_cool + 1, 255)   # not a fixed loop: look less often
            wl_wait = wl_cool
        wl_p = here; wl_st = st; wl_gen = gen; wl_snap = M[:]; wl_cyc = cyc; wl_ic = ic[0]

    def count_loop(ea, v, cost):
        """IRS COUNT / JMP *-1 (the JMP direct, back to the IRS): a counted delay loop,
        run in one step to its exit or to the first instruction boundary at or after
        ``stop`` (an event or the run's limit) -- the counter, P, the time and the
        instruction count are what they would be there had every turn run.  Taken
        from the loop's second turn in a run, so a breakpoint on it is still hit."""
        nonlocal P, loop_seen
        a = (P - 1) & pmask
        w2 = M[P]
        if not skip_ok or w2 & 0o176000 != 0o002000 or ext_off or \
                (big and not EXT and not w2 & 0o1000):
            return cost
        tgt = (w2 & 0o777) | ((P & 0o77000) if w2 & 0o1000 else 0)
        if tgt != a or ea == a or ea == P or not ea & 0o37760:
            return cost
        if loop_seen != a:
            loop_seen = a
            return cost
        span = stop - cyc
        if span <= cost:
            return cost
        period = cost + JMP_COST
        n = 0x10000 - v                     # IRSs still to come; the last one skips
        if CF[ea]:                          # a counter inside translated code
            inval(ea)
        if period * n < span:               # the loop ends before the event
            M[ea] = 0
            P = (P + 1) & pmask
            ic[0] += 2 * n
            return period * n + cost
        j = -(-(span - cost) // period)     # next boundary before the JMP
        m = -(-span // period)              # next boundary before the IRS
        if cost + period * j < period * m:
            M[ea] = (v + j) & 0xFFFF
            ic[0] += 2 * j
            return cost + period * j
        M[ea] = (v + m - 1) & 0xFFFF
        P = a
        ic[0] += 2 * m - 1
        return period * m

    def mk_ocp(fn, dev):
        def h():
            nonlocal fx
            clock.now = cyc + IO_COST
            fx += 1
            devtab[dev].ocp(fn, dev)
            return IO_COST
        return h

    def mk_sks(fn, dev):
        def h():
            nonlocal P
            clock.now = cyc + IO_COST
            if devtab[dev].sks(fn, dev):
                P = (P + 1) & pmask
                return IO_COST
            return idle(IO_COST)
        return h

    def mk_ina(fn, dev, clear):
        def h():
            nonlocal A, P, fx
            clock.now = cyc + IO_COST
            v = devtab[dev].ina(fn, dev)
            if v is None:
                return idle(IO_COST)
            fx += 1
            A = (v if clear else (A | v)) & 0xFFFF
            P = (P + 1) & pmask
            return IO_COST
        return h

    def mk_ota(fn, dev):
        def h():
            nonlocal P, fx
            clock.now = cyc + IO_COST
            if devtab[dev].ota(fn, dev, A):
                fx += 1
                P = (P + 1) & pmask
                return IO_COST
            return idle(IO_COST)
        return h

    def smk():
        nonlocal mask, stop, fx
        mask = A; stop = 0; fx += 1      # a newly unmasked request may be taken at once
        return IO_COST

    def otk():
        nonlocal C, DP, SC, EXT, ext_off, jkeep, fx
        fx += 1
        C = A >> 15
        DP = bool(A & 0x4000)
        if model.has_ext:
            if A & 0x2000:
                EXT = True; ext_off = False; jkeep = 0o100000
            else:
                ext_off = True
        SC = A & 0o37
        retable()
        return IO_COST

    def g_io_nop(cost=IO_COST):
        return cost

    def decode_io(w):
        fn = (w >> 6) & 0o17
        dev = w & 0o77
        kind = w & 0o140000
        if kind == 0o140000 and dev == 0o20:
            if fn == 0:
                return smk
            if fn == 0o10 and model.full_516:
                return otk
            if not model.full_516:
                return illegal(w)
            return g_io_nop                   # other option registers: accepted
        if kind == 0:
            return mk_ocp(fn, dev)
        if kind == 0o040000:
            return mk_sks(fn, dev)
        if kind == 0o100000:
            return mk_ina(fn & 0o7, dev, bool(fn & 0o10))
        return mk_ota(fn, dev)

    # ------------------------------------------------------------- illegal
    def illegal(w):
        policy = cfg.illegal
        if policy == "nop":
            return g_nop
        def h():
            nonlocal halted, reason, stop, P
            P = (P - 1) & pmask
            halted = True; stop = 0
            reason = (f"illegal instruction {w:06o} ({ISA.mnemonic(w)}) at {P:06o}: "
                      f"not on the {model.name}")
            return 0
        h.stops = True
        return h

    # ------------------------------------------------------------- tables
    def decode(w):
        op = (w >> 10) & 0o17
        if op == 0:
            ft = w >> 14
            return (decode_generic_b, decode_shift, decode_skip, decode_generic_a)[ft](w)
        if op == 0o14:
            return decode_io(w)
        return decode_mr(w, op)

    def decode_into(w):
        """Fill one table slot on first use (tables start empty: fast start-up)."""
        h = decode(w)
        if ext_off and (w >> 10) & 0o17 == 0o01:
            h = mk_leave_ext(h)        # DXA and OTK-off take effect at the next JMP
        T[w] = h
        return h

    def mk_leave_ext(h0):
        def h():
            nonlocal EXT, ext_off, jkeep, stop
            cost = h0()
            EXT = False; ext_off = False; jkeep = 0o140000; stop = 0
            retable()
            return cost
        return h

    def retable():
        """The handler and block tables and the index mask of the mode just entered
        (DBL/SGL switch modes often: looked up, made once)."""
        nonlocal T, xmask, BT
        mode = tables.get((EXT, DP, ext_off)) or new_mode()
        T, BT, xmask = mode
        # (the inner loop reads T and BT afresh at every instruction: no need to stop)

    def new_mode():
        nonlocal NOBLK
        # blocks are translated in each mode, not while leaving extended mode
        if use_blocks and not ext_off:
            bt = BT_OF.get((EXT, DP))
            if bt is None:
                bt = BT_OF[(EXT, DP)] = [unk] * size
        else:
            if NOBLK is None:
                NOBLK = [None] * size
            bt = NOBLK
        mode = tables[(EXT, DP, ext_off)] = ([None] * 65536, bt, pmask & (0o77777 if EXT else 0o37777))
        return mode

    # ------------------------------------------------------------- blocks
    DP_NAMES = {dp: sp for sp, dp in DP_OF.items()}
    SIMPLE_OF = {h: name for name, h in OPR.items()}
    SIMPLE_OF.update({g_iab: "IAB", g_sca: "SCA", g_nop: "NOP"})

    def classify(w, dp=None):
        """What the interpreter makes of word ``w`` (in double precision mode or not:
        ``dp``, None for the current mode), for blocks.translate: ("mr", name, extra),
        ("skip",), ("simple", name, cost), ("call", w, cost), ("mode", dp, cost) for
        DBL and SGL, or None."""
        if dp is not None and dp != DP:
            return in_mode(dp, classify, w)
        h = T[w] or decode_into(w)
        name = SIMPLE_OF.get(h)
        if name is not None:                # (an illegal word run as a NOP too)
            return ("simple", name, h.__defaults__[0])
        if h is g_dbl or h is g_sgl:
            return ("mode", h is g_dbl, h.__defaults__[0])
        if h is g_nrm:
            return ("vary", h.__defaults__[0])
        op = (w >> 10) & 0o17
        if getattr(h, "stops", False) or op == 0o14:
            return None
        if op:
            name = h.mr
            if name == "DIV":                # fetch, then the divide's steps
                return ("vary", ISA.FETCH)
            if name == "LDX":
                return ("mr", name, ISA.LDX_EXTRA)
            if name in DP_NAMES:
                return ("mr", name, ISA.MR_EXTRA[DP_NAMES[name]] + ISA.DP_EXTRA)
            return ("mr", name, ISA.MR_EXTRA[name])
        ft = w >> 14
        if ft == 2:
            return ("skip",)
        if ft in (1, 3) and hasattr(h, "cost"):      # shifts, the 516's gate codes
            return ("call", w, h.cost)
        return None

    def in_mode(dp, f, *args):
        """f(*args) with the tables of double precision mode ``dp`` (a translation
        going on past a DBL or SGL decodes the words after it in that mode)."""
        nonlocal DP
        keep = DP
        DP = dp; retable()
        try:
            return f(*args)
        finally:
            DP = keep; retable()

    def step1():
        """One instruction by the interpreter (a block's way out at its first word);
        returns the count of instructions run, 1, as blocks and unk() do (inner())."""
        nonlocal P, cyc
        w = M[P]
        P = (P + 1) & pmask
        cyc += (T[w] or decode_into(w))()
        return 1

    def unk():
        """The first times an address starts a run of instructions: interpret, and
        translate the block starting there once it is reached again."""
        p = P
        i = p + MACH[(EXT, DP)].base
        h = heat[i] + 1
        if h < HOT and (h != HOT_KNOWN or block_key(p)[0] not in translated):
            heat[i] = h
            return step1()
        b = make_block(p, i)
        BT[p] = b
        return step1() if b is None else 0

    def block_key(p):
        """What a block at ``p`` is translated from, as the key of ``translated``,
        the end of the words it may cover and the shifts among them the program
        keeps changing (holes: read when the block runs, blocks.DYN_SHIFT)."""
        # a word the program keeps changing is interpreted (a shift: a hole); a
        # bank's low words are never in a block (blocks.in_block_range): the next
        # bank's start ends it
        end = min(p + BLK.MAX_LEN + 2, size, (p | 0o37777) + 1) if p & 0o37760 else p
        holes = ()
        x = WR.find(WR_MAX, p, end)
        while x >= 0:
            if x == p or M[x] & 0o176000 != 0o040000:
                end = x
                break
            holes += (x,)
            x = WR.find(WR_MAX, x + 1, end)
        # what the translation depends on besides the words: the start's place in
        # its sector, its bank, whether its sector is a bank's first, the memory's end
        return (EXT, DP, p & 0o777, p & 0o40000, not p & 0o37000,
                p + BLK.MAX_LEN + 4 >= size, tuple(words_of(p, end, holes))), end, holes

    def words_of(lo, hi, holes):
        """The words lo..hi-1, the holes' as blocks.DYN_SHIFT."""
        ws = M[lo:hi]
        for x in holes:
            if x < hi:
                ws[x - lo] = BLK.DYN_SHIFT
        return ws

    def make_block(p, i):
        nonlocal BE
        key, end, holes = block_key(p)
        r = translated.get(key, False)
        mach = MACH[(EXT, DP)]
        if r is False:
            r = BLK.translate(p, dict(zip(range(p, end), key[-1])), classify, mach, seen,
                              M.__getitem__)
            if r is not None:
                r = r[0], r[1][1] - p
            if len(translated) > 1 << 14:
                translated.clear()
            translated[key] = r
        if r is None:            # interpreted, until one of its first two words changes
            if end > p:          # (for ever if the first keeps changing)
                watch(i, p, min(p + 2, end), holes)
            return None
        src, length = r
        code = _placed(src, p, mach)
        fn = types.FunctionType(code, globals(), code.co_name, None,
                                tuple(CELLS[n] for n in code.co_freevars))
        watch(i, p, p + length, holes)
        if BE is None:
            BE = [0] * (4 * size)
        BE[i] = EP
        return fn

    def seen(a):
        """How often the word at ``a`` has run, roughly: the times it was reached
        while no block started there (up to HOT), HOT once one does or failed to."""
        return heat[a + MACH[(EXT, DP)].base] if BT[a] is unk else HOT

    def watch(i, lo, hi, holes):
        """Block ``i`` was made from the words lo..hi-1 but its holes: a store there
        drops it."""
        spans[i] = (lo, hi, holes); bwords[i] = words_of(lo, hi, holes)
        for x in range(lo, hi):
            if x not in holes:
                cover.setdefault(x, set()).add(i)
                CF[x] = 1

    def drop(s):
        """Forget block (or failed translation) ``s``: its start is looked at again."""
        lo, hi, _ = spans.pop(s)
        del bwords[s]
        BT_OF[MODES[s // size]][s % size] = unk; heat[s] = 0
        for x in range(lo, hi):
            c = cover.get(x)
            if c is not None:
                c.discard(s)
                if not c:
                    del cover[x]; CF[x] = 0

    def inval(ea):
        """A store hit a word blocks were translated from: drop them."""
        if WR[ea] < WR_MAX:         # (counts up to WR_MAX: block_key finds it)
            WR[ea] += 1
        for s in list(cover.get(ea, ())):
            drop(s)

    def stale(s):
        """First entry of block ``s`` in this run: are its words still the same?"""
        if words_of(*spans[s]) == bwords[s]:
            BE[s] = EP
        else:
            drop(s)
        return 0

    def poke(ea, v):
        """A store by a device (the RTC's memory increment)."""
        M[ea] = v
        if CF[ea]:
            inval(ea)

    # ------------------------------------------------------------- execution
    def inner():
        nonlocal P, cyc
        m = M
        pm = pmask
        count = 0
        while cyc < stop:
            b = BT[P]
            if b is None:
                w = m[P]
                P = (P + 1) & pm
                h = T[w]
                if h is None:
                    h = decode_into(w)  # first execution of this word
                cyc += h()
                count += 1
            else:
                count += b()            # a block, or unk(): the instructions it ran
        ic[0] += count

    def inner_counted(n):
        """At most ``n`` instructions, interpreted, with no loop skipped (a skip could
        count past ``n``): the last few of an instruction-counted run (run())."""
        nonlocal P, cyc, skip_ok
        keep = skip_ok
        skip_ok = False
        k = 0
        while cyc < stop and k < n:
            w = M[P]
            P = (P + 1) & pmask
            cyc += (T[w] or decode_into(w))()
            k += 1
        ic[0] += k
        skip_ok = keep

    def inner_slow(bps, tracer, first):
        nonlocal P, cyc, halted, reason, stop
        while cyc < stop:
            if P in bps and not first:
                halted = True; reason = f"breakpoint at {P:06o}"
                return
            first = False
            w = M[P]
            if tracer is not None:
                tracer(cyc, P, w, A, B, M[0], C)
            P = (P + 1) & pmask
            cyc += (T[w] or decode_into(w))()
            ic[0] += 1

    def interrupt():
        nonlocal PI, P, cyc, EXT, pme, jkeep, start_req
        PI = False
        start_req = False
        if ilog is not None:
            ilog.append((cyc, P))
        if model.has_ext:
            pme = EXT
            if not EXT:
                EXT = True; jkeep = 0o100000
                retable()
        ea, n = EA(0o100063)
        write_low(ea, (M[ea] & jkeep) | (P & ~jkeep))
        P = (ea + 1) & pmask
        cyc += ISA.INTERRUPT + n - INDIRECT   # the level through '63 is in INTERRUPT
        ic[0] += 1

    def restart_held():
        """After a halt: True if it was a HLT while START is down, which the release
        restarts (the machine runs on from the release)."""
        nonlocal start_held, cyc, halted, reason
        if reason == "HLT" and start_held:
            start_held = False
            cyc = max(cyc, start_release)
            halted = False; reason = ""
            return True
        return False

    def run(limit, bps=(), tracer=None, max_instr=None):
        """Run until HLT, a stop, a breakpoint or machine time ``limit``."""
        nonlocal halted, reason, stop, cap, enb, PI, cyc, loop_seen, wl_p, wl_hit, EP
        halted = False; reason = ""
        EP += 1                 # memory may have been written from outside since
        loop_seen = wl_p = wl_hit = -1    # loops are skipped once seen whole in this run
        if T is None:
            retable()
        slow = bool(bps) or tracer is not None
        counted = max_instr is not None
        if not slow and not counted:
            return run_free(limit)
        first = True            # a breakpoint at the starting P does not stop at once
        while True:
            if clock.next_time <= cyc:
                clock.now = cyc
                clock.run_due()
                clock.now = cyc
            if halted:
                if restart_held():
                    continue
                break
            if cyc >= limit:
                reason = "limit"
                break
            if max_instr is not None and ic[0] >= max_instr:
                reason = "instruction limit"
                break
            if PI and enb == 0 and (bus.requests & mask or start_req):
                interrupt()
                continue
            whole = not counted     # blocks and skips (inner), or inner_counted
            if enb == 1:
                enb = 2
                stop = cap = cyc + 1
            elif counted and slow:
                stop = cap = min(cyc + 1, limit)
            else:
                cap = limit
                if not counted:
                    stop = min(limit, clock.next_time)
                    if wl_hit >= 0:
                        wait_loop(stop)
                elif skip_ok and max_instr - ic[0] > COUNTED_MARGIN:
                    # blocks and the loop skips, up to a time that fewer instructions
                    # than are left fit in (none costs less than a fetch; a skip ends
                    # at most one past its stop): the run still ends after exactly
                    # max_instr, one round at a time
                    cap = min(limit, cyc + ISA.FETCH * (max_instr - ic[0] - COUNTED_MARGIN))
                    stop = min(cap, clock.next_time)
                    whole = True
                else:
                    stop = min(limit, clock.next_time)
            if slow:
                inner_slow(bps, tracer, first)
                if halted and reason.startswith("breakpoint"):
                    break
            elif not whole:
                inner_counted(max_instr - ic[0])
            else:
                inner()
            first = False
            if enb == 2:
                enb = 0
                PI = True
        clock.now = cyc
        return reason

    def run_free(limit):
        """run() with no breakpoint, tracer or instruction count: the common case,
        and the path of every device event (one pass each), with only its tests."""
        nonlocal stop, cap, enb, PI, reason
        while True:
            nt = clock.next_time
            if nt <= cyc:
                clock.now = cyc
                clock.run_due()
                clock.now = cyc
                nt = clock.next_time
            if halted:
                if restart_held():
                    continue
                break
            if cyc >= limit:
                reason = "limit"
                break
            if PI and enb == 0 and (bus.requests & mask or start_req):
                interrupt()
                continue
            if enb == 1:
                enb = 2
                stop = cap = cyc + 1
            else:
                cap = limit
                stop = nt if nt < limit else limit
                if wl_hit >= 0:
                    wait_loop(stop)
            inner()
            if enb == 2:
                enb = 0
                PI = True
        clock.now = cyc
        return reason

    def wake(t):
        nonlocal stop
        if t < stop:
            stop = t

    def unwake(t):
        """The event due at ``t``, the earliest, was cancelled: if the inner loop was
        to stop for it, it runs on to the next one (or run()'s bound) instead."""
        nonlocal stop
        if t and stop == t:
            nt = clock.next_time
            stop = cap if cap < nt else nt

    def irq_wake():
        # a request can be taken only with interrupts enabled and its mask bit set;
        # PI and the mask change only in run() (ENB) or with a stop of their own (SMK)
        nonlocal stop
        if PI and bus.requests & mask:
            stop = 0

    def steal(half):
        nonlocal cyc
        cyc += half
        clock.now = cyc

    def press_start(hold):
        nonlocal start_held, start_release, stop, start_req
        start_held = True; start_release = clock.now + hold
        clock.at(start_release, release_start, "START released")

    def release_start():
        nonlocal start_held, start_req, stop
        if start_held:          # released while running: a start-button interrupt
            start_held = False
            start_req = True
            stop = 0

    def master_clear():
        nonlocal A, B, P, C, SC, PI, enb, EXT, ext_off, DP, pme, mask, jkeep, halted
        nonlocal start_req
        A = B = P = C = 0
        SC = 0o77
        PI = False; enb = 0; EXT = False; ext_off = False; DP = False; pme = False
        mask = 0; jkeep = 0o140000; halted = True; start_req = False
        bus.reset()
        retable()

    def get(name):
        return {"A": A, "B": B, "P": P, "C": C, "X": M[0], "SC": SC, "PI": PI,
                "MASK": mask, "EXT": EXT, "DP": DP, "SS": SS, "CYC": cyc,
                "HALTED": halted, "REASON": reason, "ENB": enb, "BLOCKS": len(spans),
                "WAITED": waited}[name]

    def put(name, v):
        nonlocal A, B, P, C, SC, PI, mask, SS, cyc, unprot, skip_ok, ilog
        if name == "A": A = v & 0xFFFF
        elif name == "B": B = v & 0xFFFF
        elif name == "P": P = v & pmask
        elif name == "C": C = v & 1
        elif name == "X": M[0] = v & 0xFFFF
        elif name == "SC": SC = v & 0o77
        elif name == "PI": PI = bool(v)
        elif name == "MASK": mask = v & 0xFFFF
        elif name == "SS": SS = v & 0o36
        elif name == "CYC": cyc = v; clock.now = v
        elif name == "PROTECT": unprot = not v
        elif name == "IDLE_SKIP": skip_ok = bool(v)
        elif name == "ILOG": ilog = v
        else: raise KeyError(name)

    def pc_now():
        return P

    def request_stop(why):
        nonlocal halted, reason, stop
        halted = True; reason = why; stop = 0

    def _cells():               # the cells a block's function closes over
        return (A, B, C, SC, P, cyc, M, CF, ic, T, stop, inval, write_low, step1,
                BE, EP, stale, SS, decode_into, dpadd)
    CELLS = dict(zip(_cells.__code__.co_freevars, _cells.__closure__))
    assert set(BLK.FREE) <= set(CELLS)

    clock.wake = wake
    clock.unwake = unwake
    bus.on_irq = irq_wake
    return dict(run=run, get=get, put=put, steal=steal, press_start=press_start,
                master_clear=master_clear, pc=pc_now,
                request_stop=request_stop, poke=poke)

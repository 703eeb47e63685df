"""DIV as the high-speed arithmetic option does it: a fixed non-restoring sequence.

Why step by step: the hardware never stops early.  On overflow (a zero divisor
included) it runs the same sequence with the shifting suppressed and leaves whatever
the sequence produced in A and B; and its length depends on whether the remainder
needs a second correction step, which a formula cannot tell.  The facts (register
transfers, the 17-bit adder, the test of the first step, the +1 quotient correction)
are those of Adrian Wise's schematic-based 316/516 model; docs/emulator.md (DIV) says
what they mean for programs and what the 116 is taken to do.
"""
from __future__ import annotations

from functools import lru_cache

USUAL_STEPS = 18       # half-cycle steps when no second correction step is needed


def _signed(w: int) -> int:
    """A 16-bit word as a signed number."""
    return w - ((w & 0x8000) << 1)


@lru_cache(maxsize=1 << 16)   # a pure function of three words; diagnostics repeat them
def divide(a: int, b: int, m: int) -> tuple[int, int, int, int]:
    """Divide A,B (A signed, B's low 15 bits) by M, words in and out.

    Returns (A, B, C, steps): A the quotient, B the remainder (the dividend's sign),
    C = 1 on overflow, steps the number of half-cycle steps (18, or 19 with a second
    correction).  On overflow A and B hold the sequence's partial results.
    """
    dividend_neg = a >> 15
    divisor_neg = m >> 15
    divisor = _signed(m)
    # the adder moves its input toward zero by the divisor: it subtracts the divisor
    # when the input's sign agrees with the divisor's, adds it otherwise;
    # toward[sign ^ divisor_neg] is what it adds
    toward = (-divisor, divisor)

    # step 1: the trial.  Unless it changes the sign, |A| >= |M| and the quotient
    # cannot fit: overflow, and steps 2-16 leave A, B and the adder as they are.
    # (d >> 15) & 1 is bit 1 of the adder output d, the 16-bit sign; the adder has a
    # bit 0 above it, so d is kept as a signed number wider than a word.
    d = _signed(a) + toward[dividend_neg ^ divisor_neg]
    fits = (d >> 15) & 1 != dividend_neg
    if fits:
        for _ in range(15):            # steps 2-16: shift A,B left, a quotient bit in
            differ = ((d >> 15) & 1) ^ divisor_neg   # quotient bit: signs agree
            x = ((d << 1) | ((b >> 14) & 1)) & 0xFFFF
            b = ((b << 1) | differ ^ 1) & 0xFFFF
            d = x - ((x & 0x8000) << 1) + toward[differ]
    # step 17: the last quotient bit; A takes the adder output without a shift
    s = (d >> 15) & 1
    if fits:
        b = ((b << 1) | s ^ divisor_neg ^ 1) & 0xFFFF
    steps = USUAL_STEPS
    if not (d == 0 or (s == 0 and dividend_neg == 0)):
        # the remainder is not yet final: a correction through the adder; if that
        # leaves it with the wrong sign, step 18 repeats it (step 19, one more half-cycle)
        d = (d if s == 0 else _signed(d & 0xFFFF)) + toward[s ^ divisor_neg]
        s = (d >> 15) & 1
        if not (d == 0 or s == dividend_neg):
            d = (d & 0xFFFF) + toward[s ^ divisor_neg]
            steps += 1
    # the last step: B gets the remainder, A the quotient, plus one when the
    # remainder's sign differs from the divisor's; a quotient of 2^15 overflows there
    q = _signed(b) + (((d >> 15) & 1) != divisor_neg)
    c = 0 if fits and q != 0x8000 else 1
    return q & 0xFFFF, d & 0xFFFF, c, steps

"""DIV step by step (emulator/divide.py): results, C, SC and half-cycles, in range and not.

The in-range cases follow from arithmetic (quotient truncated toward zero, remainder
with the dividend's sign) and the rule of docs/emulator.md for the second correction
step; the overflow and divisor -32768 vectors are what the sequence leaves, checked
against A. Wise's schematic-based model when this test was written.
"""
import random

import pytest

from emulator.divide import divide

DIV = 0o036000


def words(n):
    """A dividend as the A,B pair DIV takes (B's bit 1 left clear)."""
    return (n >> 15) & 0xFFFF, n & 0o77777


# name: (A, B, M) -> (A, B, C, second correction step)
CASES = {
    # every sign combination, even and odd quotients, with and without remainder
    "+/+": (words(100), 7, 0o16, 2, 0, 0),
    "+/+ exact": (words(98), 7, 0o16, 0, 0, 0),
    "+/-": (words(100), -7, -14, 2, 0, 0),
    "+/- odd quotient": (words(50), -7, -7, 1, 0, 0),
    "-/+ even quotient": (words(-100), 7, -14, -2, 0, 0),
    "-/+ odd quotient": (words(-50), 7, -7, -1, 0, 1),
    "-/+ odd, exact": (words(-105), 7, -15, 0, 0, 0),
    "-/- even quotient": (words(-100), -7, 14, -2, 0, 0),
    "-/- odd quotient": (words(-50), -7, 7, -1, 0, 1),
    "0/+": (words(0), 5, 0, 0, 0, 0),
    "0/-": (words(0), -5, 0, 0, 0, 0),
    "large": (words(1000000), 1440, 694, 640, 0, 0),
    "large, negative": (words(-1000000), 1440, -694, -640, 0, 0),
    "largest quotient": (words(32767 * 32767 + 32766), 32767, 32767, 32766, 0, 0),
    "most negative fitting quotient": (words(-32767 * 32767 - 32766), 32767, -32767, -32766, 0, 1),
    # quotient -32768: delivered only for a negative dividend divided exactly
    "-32768 exactly": (words(-32768), 1, -32768, 0, 0, 0),
    "-65536 / 2": (words(-65536), 2, -32768, 0, 0, 0),
    "-65537 / 2": (words(-65537), 2, -32768, -1, 1, 1),
    "32768 / -1": (words(32768), -1, 1, 0, 1, 0),
    # overflow: |A| >= |M| at the first step, the shifts are suppressed
    "32768 / 1": (words(32768), 1, 0, 0, 1, 0),
    "overflow, positive": ((5, 0o12345), 3, 0o12345, 2, 1, 0),
    "overflow, negative": ((0o177773, 7), 3, 8, -2, 1, 1),
    # zero divisor: A and B exchanged, B + 1 when the dividend is negative
    "zero divisor": ((0o1234, 0o4321), 0, 0o4321, 0o1234, 1, 0),
    "zero divisor, negative": ((0o177777, 0o100005), 0, 0o100006, -1, 1, 0),
    "zero by zero": ((0, 0), 0, 0, 0, 1, 0),
    # divisor -32768: a negative multiple with quotient 1 (mod 4) leaves one short
    "-32768 / -32768": (words(-32768), -32768, 0, -32768, 0, 0),
    "-163840 / -32768": (words(-5 * 32768), -32768, 4, -32768, 0, 0),
    "-98304 / -32768": (words(-3 * 32768), -32768, 3, 0, 0, 0),
    "163847 / -32768": (words(5 * 32768 + 7), -32768, -5, 7, 0, 0),
}


@pytest.mark.parametrize("model, usual", [("ddp116", 20), ("h316", 21), ("ddp516", 21)])
@pytest.mark.parametrize("name", CASES)
def test_div_results_and_half_cycles(run, name, model, usual):
    (a, b), m, q, rem, carry, longer = CASES[name]
    r = run([DIV | 0o200], model=model, a=a, b=b, c=1 - carry, data={0o200: m & 0xFFFF})
    assert (r.a, r.b, r.c) == (q & 0xFFFF, rem & 0xFFFF, carry)
    assert r.sc == rem & 0o77            # SC ends holding B's low six bits
    assert r.cycles == usual + longer


def test_b_bit_1_is_not_part_of_the_dividend(run):
    r = run([DIV | 0o200], a=0, b=0o100144, data={0o200: 7})
    assert (r.a, r.b, r.c) == (14, 2, 0)


def _arith(n, d):
    q = abs(n) // abs(d)
    if (n < 0) != (d < 0):
        q = -q
    return q, n - q * d


@pytest.mark.parametrize("seed", range(4))
def test_quotients_that_fit_agree_with_arithmetic(seed):
    """Random dividends and divisors (not -32768): in range the sequence gives the
    arithmetic result, and it is one step longer exactly for a negative dividend
    with a remainder and an odd quotient."""
    rnd = random.Random(seed)
    checked = 0
    while checked < 3000:
        d = rnd.randint(-32767, 32767)
        n = rnd.randint(-(1 << 30), (1 << 30) - 1) >> rnd.randint(0, 30)
        if d == 0:
            continue
        q, rem = _arith(n, d)
        if not -32767 <= q <= 32767:
            continue
        a, b = words(n)
        longer = int(n < 0 and rem != 0 and q % 2 == 1)
        assert divide(a, b, d & 0xFFFF) == (q & 0xFFFF, rem & 0xFFFF, 0, 18 + longer)
        checked += 1


def _signed(w):
    return w - ((w & 0x8000) << 1)


@pytest.mark.parametrize("seed", range(2))
def test_every_overflow_sets_c(seed):
    rnd = random.Random(seed)
    for _ in range(3000):
        a, b, m = rnd.getrandbits(16), rnd.getrandbits(16), rnd.getrandbits(16)
        d = _signed(m)
        if d and -32768 <= _arith(_signed(a) * 32768 + (b & 0o77777), d)[0] <= 32767:
            continue
        assert divide(a, b, m)[2] == 1


@pytest.mark.parametrize("seed", range(2))
def test_overflow_at_the_first_step_leaves_the_partial_results(seed):
    """A >= |M| or A < -|M| (a zero divisor included): the rule of docs/emulator.md."""
    rnd = random.Random(seed)
    checked = 0
    while checked < 3000:
        a, b = rnd.getrandbits(16), rnd.getrandbits(16)
        m = rnd.choice([0, rnd.getrandbits(16), rnd.getrandbits(16) >> rnd.randint(0, 15)])
        sa, am = _signed(a), abs(_signed(m))
        if -am <= sa < am:
            continue
        twice = sa <= -2 * am
        rem = sa + 2 * am if twice else sa - am if sa >= 0 else sa + am
        longer = int(-2 * am < sa < -am)
        q = _signed(b) + (((rem >> 15) & 1) != m >> 15)
        assert divide(a, b, m) == (q & 0xFFFF, rem & 0xFFFF, 1, 18 + longer)
        checked += 1

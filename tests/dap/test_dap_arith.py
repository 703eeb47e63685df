"""dap_src/lib/arith.dap against numpy: SINX2, COSX2, ATNX2, ATN2, SRND, DIV.

Each routine runs on the emulated DDP-116 for hundreds of inputs spread over its
whole range; the results are compared in one vectorised step with the exact value
of the *input word* (so the input's own quantisation is not charged to the
routine).  Error bounds are in counts of the output's least significant bit.
"""
import numpy as np
import pytest

REV = 8192          # one revolution, B2
ONE = 16384         # 1.0, B1

# error bounds (output LSBs), the accuracy the library promises in its headers
SIN_BOUND = 1.0
ATN_BOUND = 1.0
ATN2_BOUND = 1.0


def angles():
    rng = np.random.default_rng(116)
    grid = np.arange(-32768, 32768, 37)                    # every quadrant, 4 turns
    special = np.array([0, 1, -1, 0o4000, 0o10000, 0o14000, 0o20000, -0o4000,
                        0o3777, 0o4001, 32767, -32768, 0o2000])
    return np.concatenate([grid, special, rng.integers(-32768, 32768, 200)])


def test_sinx2_whole_range(session):
    a = angles()
    out, cyc = session.call_many("SINX2", a)
    exact = np.sin(2 * np.pi * a / REV) * ONE
    err = np.abs(out - exact)
    assert err.max() <= SIN_BOUND, (a[err.argmax()], out[err.argmax()], exact[err.argmax()])
    assert np.all(np.abs(out) <= ONE)
    assert cyc.max() < 120


def test_sinx2_exact_points(session):
    out, _ = session.call_many("SINX2", [0, 0o4000, 0o10000, 0o14000, 0o2000])
    assert list(out[:4]) == [0, ONE, 0, -ONE]
    assert out[4] == round(ONE * np.sqrt(0.5))


def test_cosx2_whole_range(session):
    a = angles()
    out, _ = session.call_many("COSX2", a)
    exact = np.cos(2 * np.pi * a / REV) * ONE
    err = np.abs(out - exact)
    assert err.max() <= SIN_BOUND, (a[err.argmax()], out[err.argmax()])


def test_sin_cos_identity(session):
    a = np.arange(0, REV, 61)
    s, _ = session.call_many("SINX2", a)
    c, _ = session.call_many("COSX2", a)
    norm = (s.astype(float) ** 2 + c.astype(float) ** 2) / ONE ** 2
    assert np.all(np.abs(norm - 1) < 3e-4)


def test_atnx2_whole_range(session):
    t = np.concatenate([np.arange(-ONE, ONE + 1, 29), [ONE, -ONE, 0, 1, -1]])
    out, cyc = session.call_many("ATNX2", t)
    exact = np.arctan(t / ONE) / (2 * np.pi) * REV
    err = np.abs(out - exact)
    assert err.max() <= ATN_BOUND, (t[err.argmax()], out[err.argmax()], exact[err.argmax()])
    assert out.min() >= -REV // 8 and out.max() <= REV // 8
    assert cyc.min() == cyc.max()          # straight-line code


def test_atn2_full_circle(session):
    rng = np.random.default_rng(5)
    y = rng.integers(-32767, 32768, 300)
    x = rng.integers(-32767, 32768, 300)
    y[:60] = rng.integers(-9, 10, 60)                      # small vectors too
    x[:60] = rng.integers(-9, 10, 60)
    axes = np.array([[1, 0], [0, 1], [-1, 0], [0, -1], [5, 5], [-5, 5], [-5, -5], [5, -5]])
    y = np.concatenate([y, axes[:, 1] * 1000])
    x = np.concatenate([x, axes[:, 0] * 1000])
    keep = (x != 0) | (y != 0)
    y, x = y[keep], x[keep]
    out, _ = session.call_many("ATN2", y, x)
    exact = np.arctan2(y, x) / (2 * np.pi) * REV
    d = out - exact
    d = (d + REV / 2) % REV - REV / 2                      # -1/2 rev == +1/2 rev
    assert np.abs(d).max() <= ATN2_BOUND, (y[np.abs(d).argmax()], x[np.abs(d).argmax()])
    assert out.min() > -REV // 2 and out.max() <= REV // 2
    assert session.call("ATN2", a=0, b=0).a == 0
    assert session.call("ATN2", a=0, b=-100).signed_a == REV // 2


def test_srnd(session):
    rng = np.random.default_rng(3)
    p = rng.integers(-2 ** 30, 2 ** 30, 300)
    hi, lo = p >> 15, p & 0x7FFF
    out, _ = session.call_many("SRND", hi, lo)
    assert np.array_equal(out, np.floor(p / 2 ** 15 + 0.5).astype(np.int64))
    r = session.call("SRND", a=0o77777, b=0o40000)
    assert r.a == 0o100000 and r.c == 1
    assert session.call("SRND", a=5, b=0o37777).a == 5


def _div(session, n, d):
    return session.call("DIV", a=int(n) >> 15, b=int(n) & 0x7FFF, args=["DAC   DVSR"],
                        data=[("DVSR", "DEC", str(int(d)))])


def test_div_rounds_to_nearest(session):
    rng = np.random.default_rng(4)
    n = np.concatenate([rng.integers(-2 ** 30, 2 ** 30, 200), rng.integers(-3000, 3000, 100)])
    d = np.concatenate([rng.integers(-32767, 32768, 200), rng.integers(-40, 41, 100)])
    d[d == 0] = 7
    q = n / d
    expect = np.sign(q) * np.floor(np.abs(q) + 0.5)
    fits = np.abs(expect) <= 32767
    res = [_div(session, a, b) for a, b in zip(n, d)]
    out = np.array([r.signed_a for r in res])
    c = np.array([r.c for r in res])
    assert np.array_equal(out[fits], expect[fits])
    assert np.all(c[fits] == 0)
    assert np.all(c[~fits & (np.abs(q) >= 32768)] == 1)


def test_div_halves_away_from_zero_and_overflow(session):
    assert _div(session, 5, 2).signed_a == 3
    assert _div(session, -5, 2).signed_a == -3
    assert _div(session, 5, -2).signed_a == -3
    assert _div(session, 7, 2).signed_a == 4
    assert _div(session, 1, 3).signed_a == 0
    assert _div(session, 2, 3).signed_a == 1
    assert _div(session, 1, 0).c == 1
    assert _div(session, 2 ** 30 - 1, 1).c == 1


@pytest.mark.slow
def test_sinx2_cosx2_exhaustive_one_revolution(session):
    a = np.arange(REV)
    for entry, fn in (("SINX2", np.sin), ("COSX2", np.cos)):
        out, _ = session.call_many(entry, a)
        assert np.abs(out - fn(2 * np.pi * a / REV) * ONE).max() <= SIN_BOUND, entry


@pytest.mark.slow
def test_atnx2_exhaustive(session):
    t = np.arange(-ONE, ONE + 1)
    out, _ = session.call_many("ATNX2", t)
    assert np.abs(out - np.arctan(t / ONE) / (2 * np.pi) * REV).max() <= ATN_BOUND

"""dap_src/lib/tty.dap on the emulated ASR-33: input forms of Appendix I, the slash on
illegal input, the ASR's local copy, scaled output (OUTP, TANG), octal in/out, messages."""
from fractions import Fraction
import math

import numpy as np
import pytest



# ------------------------------------------------------------------ reference model
def ref_parse(keys: str):
    """The number INPT/IANG end up with, following the documented rules: blanks
    and RETURNs before it skipped, optional sign first, digits with at most one
    point, at least one digit, CR or a blank; anything illegal types '/' and starts
    again at once.  Returns (Fraction, paper, the keys left)."""
    echo = ""
    i = 0
    while True:
        sign, ipart, frac, point, ndig, pos = 1, 0, "", False, 0, 0
        while True:
            ch = keys[i]; i += 1
            echo += "\r\n" if ch == "\r" else ch
            ok = True
            if ch <= " ":
                if not pos:
                    continue                      # before the number: skipped
                if ch in "\r " and ndig:
                    f = Fraction(int(frac[:4] or "0"), 10 ** len(frac[:4]))
                    return sign * (ipart + f), echo, keys[i:]
                ok = False
            elif ch.isdigit():
                pos += 1
                ndig += 1
                if point:
                    frac += ch
                else:
                    ipart = ipart * 10 + int(ch)
                    ok = ipart <= 32767
            elif ch == "." and not point:
                pos += 1
                point = True
            elif ch in "+-" and pos == 0:
                pos += 1
                sign = -1 if ch == "-" else 1
            else:
                ok = False
            if not ok:
                echo += "/"
                break


def round_away(x: Fraction) -> int:
    """Round half away from zero (magnitude rounded, then the sign)."""
    m = math.floor(abs(x) + Fraction(1, 2))
    return -m if x < 0 else m


def ref_outp(word: int, n: int, d: int) -> str:
    mag = Fraction(abs(word), 2 ** (15 - n))
    units = math.floor(mag * 10 ** d + Fraction(1, 2))
    ip, fp = divmod(units, 10 ** d)
    s = ("-" if word < 0 else "") + str(ip)
    return s + (f".{fp:0{d}d}" if d else "")


def ref_tang(word: int) -> str:
    return ref_outp_deg(Fraction(word * 360, 8192))


def ref_outp_deg(deg: Fraction) -> str:
    units = math.floor(abs(deg) * 100 + Fraction(1, 2))
    ip, fp = divmod(units, 100)
    return ("-" if deg < 0 else "") + f"{ip}.{fp:02d}"


def inpt(tty, keys, n=8):
    return tty.call("INPT", args=[f"DEC   {n}"], keys=keys, limit_s=60)


# ------------------------------------------------------------------ INPT
APPENDIX_I = ["+2", "2", "2.0", "-2", "-2.0", ".2", "0.2"]


@pytest.mark.parametrize("text", APPENDIX_I)
def test_inpt_appendix_i_forms(tty, text):
    r = inpt(tty, text + "\r")
    assert r.signed_a == round_away(Fraction(text) * 128)
    assert r.printed == text + "\r\n"                 # the ASR's copy, then IASR's LF
    assert "/" not in r.printed


def test_inpt_mixed_fractions_and_integers_vectorised(tty):
    rng = np.random.default_rng(33)
    vals = rng.uniform(-255, 255, 60)
    places = rng.integers(0, 5, 60)
    texts = [f"{v:.{k}f}" if k else str(int(v)) for v, k in zip(vals, places)]
    texts += ["255.99", "-255.99", "0", "-0", "0.0078", ".5", "+127.5", "1.23456"]
    got = np.array([inpt(tty, t + "\r").signed_a for t in texts])
    want = np.array([round_away(ref_parse(t + "\r")[0] * 128) for t in texts])
    assert np.array_equal(got, want), [(t, g, w) for t, g, w in zip(texts, got, want) if g != w]


@pytest.mark.parametrize("n", [0, 1, 2, 8, 12, 15])
def test_inpt_scalings(tty, n):
    cases = {0: ["0.5", "-0.25", ".999"], 1: ["1.5", "-1.75", ".7071"],
             2: ["3.5", "-2.0", "0.125"], 8: ["100.5", "-200.25"],
             12: ["2047.5", "-1.5"], 15: ["32767", "-32767", "12.5"]}[n]
    for t in cases:
        r = inpt(tty, t + "\r", n)
        assert r.signed_a == round_away(Fraction(t) * 2 ** (15 - n)), (t, n)


ILLEGAL = ["2.3.4\r5\r", "2-\r7\r", "--2\r3\r", "+\r1\r", ".\r2\r", "- 4\r", "2\x07\r6\r",
           "A\r8\r", "1,5\r9\r", "99999\r1\r", "1+\r1\r", "256\r10\r", "-256\r-3\r"]


@pytest.mark.parametrize("keys", ILLEGAL)
def test_inpt_illegal_types_slash_and_waits(tty, keys):
    r = inpt(tty, keys)
    value, echo, rest = ref_parse(keys)
    # 256 and -256 pass the syntax but not B8: INPT types the slash itself
    while abs(round_away(value * 128)) > 32767:
        echo += "/"
        value, more, rest = ref_parse(rest)
        echo += more
    assert r.signed_a == round_away(value * 128)
    assert r.printed == echo
    assert "/" in r.printed


@pytest.mark.parametrize("keys, value, paper", [
    ("\r  \r 4\r", 4, "\r\n  \r\n 4\r\n"),        # blanks and RETURNs before it: skipped
    ("2.5 ", 2.5, "2.5 "),                               # a blank ends it, as the RETURN
    ("  -7 X", -7, "  -7 "),                             # (X is left for the next read)
])
def test_inpt_skips_blanks_before_and_a_blank_ends_it(tty, keys, value, paper):
    r = inpt(tty, keys)
    assert r.signed_a == round_away(Fraction(value) * 128)
    assert r.printed == paper


def test_iang_a_blank_ends_the_angle(tty):
    r = tty.call("IANG", keys=" 90 ", limit_s=60)
    assert r.signed_a == 2048 and r.printed == " 90 "


def test_inpt_rounds_to_nearest(tty):
    assert inpt(tty, "0.004\r").signed_a == 1            # 0.512 LSB -> 1
    assert inpt(tty, "0.0039\r").signed_a == 0           # 0.4992 LSB -> 0
    assert inpt(tty, "-0.004\r").signed_a == -1


# ------------------------------------------------------------------ IANG / TANG
def test_iang_degrees_to_revolutions(tty):
    texts = ["90", "-90", "45.5", "-45.5", "0", "359.99", "720", "-1439.9", "0.02", "180.0"]
    got = np.array([tty.call("IANG", keys=t + "\r", limit_s=60).signed_a for t in texts])
    want = np.array([round_away(Fraction(t) * 8192 / 360) for t in texts])
    assert np.array_equal(got, want)


def test_iang_out_of_range_slash(tty):
    r = tty.call("IANG", keys="1440\r-30\r", limit_s=60)
    assert r.signed_a == round_away(Fraction(-30) * 8192 / 360)
    assert r.printed == "1440\r\n/-30\r\n"


def test_tang_types_degrees(tty):
    rng = np.random.default_rng(9)
    words = list(rng.integers(-32767, 32768, 40)) + [0, 1, -1, 0o4000, -0o4000, 0o10000,
                                                     2731, -683, 32767, -32768]
    out = [tty.call("TANG", a=int(w)).printed for w in words]
    assert out == [ref_tang(int(w)) for w in words]
    assert tty.call("TANG", a=0o4000).printed == "90.00"


# ------------------------------------------------------------------ OUTP
@pytest.mark.parametrize("n,d", [(8, 2), (8, 3), (8, 0), (2, 4), (0, 4), (15, 0), (15, 1), (1, 4)])
def test_outp_scaled_output(tty, n, d):
    rng = np.random.default_rng(n * 10 + d)
    words = list(rng.integers(-32768, 32768, 25)) + [0, 1, -1, 32767, -32768, min(2 ** (15 - n), 32767)]
    got = [tty.call("OUTP", a=int(w), args=[f"DEC   {n}", f"DEC   {d}"]).printed for w in words]
    assert got == [ref_outp(int(w), n, d) for w in words]


def test_outp_examples(tty):
    def outp(w, n=8, d=2):
        return tty.call("OUTP", a=w, args=[f"DEC   {n}", f"DEC   {d}"]).printed
    assert outp(960) == "7.50"
    assert outp(-32) == "-0.25"
    assert outp(0) == "0.00"
    assert outp(127, 8, 2) == "0.99"        # 0.9921875
    assert outp(-32768) == "-256.00"


# ------------------------------------------------------------------ octal, text
def test_inpo_and_outo(tty):
    for v in [0, 1, 0o7, 0o1777, 0o177777, 0o100000, 0o12345]:
        assert tty.call("INPO", keys=f"{v:o}\r", limit_s=60).a == v
        assert tty.call("OUTO", a=v).printed == f"{v:o}"


def test_inpo_illegal(tty):
    r = tty.call("INPO", keys="18\r1777\r", limit_s=60)
    assert r.a == 0o1777 and r.printed == "18/\r\n/1777\r\n"
    r = tty.call("INPO", keys="1234567\r12\r", limit_s=60)   # 7 digits overflow
    assert r.a == 0o12 and r.printed == "1234567/\r\n/12\r\n"


def test_mssg_crlf_t2cr_out2(tty):
    r = tty.call("MSSG", args=["DAC   MSG"], data=[("MSG", "DEC", "5"), ("", "BCI", "3,DIST: ")])
    assert r.printed == "DIST:"
    r = tty.call("MSSG", args=["DAC   MSG"], data=[("MSG", "DEC", "6"), ("", "BCI", "3,ABCDEF")])
    assert r.printed == "ABCDEF"
    assert tty.call("CRLF").printed == "\r\n"
    assert tty.call("OUT2", a=(0o301 << 8) | 0o302).printed == "AB"
    assert tty.call("OUT2", a=0o257 << 8).printed == "/"            # NUL half not typed
    assert tty.call("T2CR", a=(0o305 << 8) | 0o322).printed == "\r\nER"
    assert tty.call("OUT1", a=0o252).printed == "*"


def test_typed_ahead_keys_print_where_they_fall(tty):
    """All keys typed at once: the key after the illegal '.' is already printing
    when INPT wants its slash, so the slash waits and follows it; so does the LF
    after the RETURN.  Every key is printed once and none is lost."""
    r = tty.call("INPT", args=["DEC   8"], keys="2.3.4\r5\r", typeahead=True, limit_s=60)
    assert r.signed_a == 4 * 128
    assert r.printed == "2.3.4/\r5\n"
    assert tty.asr.keys_pending                    # "5\r" is still there for the next read
    assert tty.call("INPT", args=["DEC   8"], limit_s=60).signed_a == 5 * 128


def test_iasr_reads_one_key_the_asr_prints_it(tty):
    r = tty.call("IASR", keys="Q")
    assert r.a == 0o321 and r.printed == "Q"
    r = tty.call("IASR", keys="\r")
    assert r.a == 0o215 and r.printed == "\r\n"
    r = tty.call("IASR", keys="a")                 # the ASR keyboard is upper case
    assert r.a == 0o301


def test_mask_and_modes(tty):
    """MAOF clears the TTY mask bit, MARS sets it and leaves the ASR in input mode."""
    tty.call("OUT2", a=(0o301 << 8) | 0o302)
    regs = tty.machine.cpu.registers()
    assert regs["MASK"] & 0o40 and not tty.asr.output_mode
    tty.call("MAOF")
    assert not tty.machine.cpu.registers()["MASK"] & 0o40
    tty.call("MARS")
    assert tty.machine.cpu.registers()["MASK"] & 0o40


def test_output_takes_teletype_time(tty):
    r = tty.call("MSSG", args=["DAC   MSG"], data=[("MSG", "DEC", "5"), ("", "BCI", "3,DIST: ")])
    seconds = r.cycles * 1.72e-6
    assert 0.49 < seconds < 0.51                    # 5 characters at 10 per second


def test_iang_random_degrees_vectorised(tty):
    rng = np.random.default_rng(21)
    vals = rng.uniform(-1439, 1439, 80)
    places = rng.integers(0, 4, 80)
    texts = [f"{v:.{k}f}" if k else str(int(v)) for v, k in zip(vals, places)]
    got = np.array([tty.call("IANG", keys=t + "\r", limit_s=60).signed_a for t in texts])
    want = np.array([round_away(Fraction(t) * 8192 / 360) for t in texts])
    assert np.array_equal(got, want), [(t, g, w) for t, g, w in zip(texts, got, want) if g != w]


def test_iang_illegal_character(tty):
    r = tty.call("IANG", keys="4S\r45\r", limit_s=60)
    assert r.printed == "4S/\r\n45\r\n"       # the RETURN after the slash is skipped
    assert r.signed_a == 1024


def test_idist_like_dialogue(tty):
    """What IDIST will do: prompt, read inches B8, and (here) type the value back."""
    r = tty.call("MSSG", args=["DAC   MSG", "CALL  INPT", "DEC   8", "STA   DIST",
                               "CALL  CRLF", "LDA   DIST", "CALL  OUTP", "DEC   8", "DEC   2"],
                 data=[("MSG", "DEC", "6"), ("", "BCI", "3,DIST: "), ("DIST", "DEC", "0")],
                 keys="7.5\r", limit_s=60)
    assert r.printed == "DIST: 7.5\r\n\r\n7.50"
    assert tty.read("MSSG", "DIST", args=["DAC   MSG", "CALL  INPT", "DEC   8", "STA   DIST",
                                          "CALL  CRLF", "LDA   DIST", "CALL  OUTP", "DEC   8",
                                          "DEC   2"],
                    data=[("MSG", "DEC", "6"), ("", "BCI", "3,DIST: "),
                          ("DIST", "DEC", "0")]) == [960]

"""Issue 13, class by class, through the command line as a user types it: a one-line
message naming the file or option, a non-zero exit, no traceback, no destroyed input,
outputs complete or absent."""
import os
import signal
import subprocess
import sys
import time
from fractions import Fraction

import pytest

from assembler.assemble import assemble
from assembler.constants import dec_words
from assembler.frames import encode_block
from assembler.slst import BLOCK_GAP, LOADER_LENGTH, _pal_checksum, build_slst, parse_slst
from tools.boot import ROOT
from tools.cli import main

DEMO = ROOT / "dap_src" / "demo" / "hello.dap"
SOURCE = "     REL\nSTRT LDA   =5\n     HLT\n     END   STRT\n"
BAD_SOURCE = "     REL\n     FOO   1\n     END\n"


class Ran(tuple):
    """(exit status, stderr), and .out for standard output."""


def run(capsys, *argv):
    """ddp116 ARGV in this process; (exit status, stderr), with no traceback."""
    status = main([str(a) for a in argv])
    captured = capsys.readouterr()
    assert "Traceback" not in captured.err and "internal error" not in captured.err, \
        captured.err
    ran = Ran((status, captured.err))
    ran.out = captured.out
    return ran


def one_line(err):
    lines = [x for x in err.splitlines() if x.strip()]
    assert len(lines) == 1, err
    return lines[0]


# --- 1. files destroyed -----------------------------------------------------------------

def test_asm_of_an_object_named_file_with_an_error_keeps_it(tmp_path, capsys):
    src = tmp_path / "prog.obj"
    src.write_text(BAD_SOURCE)
    status, err = run(capsys, "asm", src)
    assert status == 2 and "prog.obj is also an input" in err
    assert src.read_text() == BAD_SOURCE


@pytest.mark.parametrize("option", ["-o", "--listing"])
def test_asm_never_writes_over_its_source(tmp_path, capsys, option):
    src = tmp_path / "h.dap"
    src.write_text(SOURCE)
    status, err = run(capsys, "asm", src, option, src)
    assert status == 2 and "also an input" in one_line(err)
    assert src.read_text() == SOURCE


def test_asm_output_is_complete_or_absent(tmp_path, capsys):
    src = tmp_path / "p.dap"
    src.write_text(SOURCE)
    assert run(capsys, "asm", src)[0] == 0
    good = (tmp_path / "p.obj").read_bytes()
    src.write_text(BAD_SOURCE)
    assert run(capsys, "asm", src)[0] == 1
    assert not (tmp_path / "p.obj").exists()            # the stale output went
    src.write_text(SOURCE)
    status, err = run(capsys, "asm", src, "-o", tmp_path / "missing" / "p.obj")
    assert status == 2 and "cannot write output" in one_line(err)
    assert run(capsys, "asm", src)[0] == 0
    assert (tmp_path / "p.obj").read_bytes() == good
    assert sorted(p.name for p in tmp_path.iterdir()) == ["p.dap", "p.obj"]   # no temp


@pytest.mark.parametrize("option", ["--transcript", "--ptp", "--trajectory"])
def test_boot_outputs_never_write_over_an_input(tmp_path, capsys, option):
    src = tmp_path / "hello.dap"
    src.write_bytes(DEMO.read_bytes())
    status, err = run(capsys, "boot", src, "--speed", "max", "--keys", "q", option, src)
    assert status == 2 and "also an input" in one_line(err)
    assert src.read_bytes() == DEMO.read_bytes()


def test_monitor_ptp_never_writes_over_the_script(tmp_path, capsys):
    script = tmp_path / "s.txt"
    text = f"ptp {script}\nq\n"
    script.write_text(text)
    ran = run(capsys, "monitor", script)
    assert ran[0] == 0 and "is an input of this run; not written over" in ran.out
    assert script.read_text() == text


# --- 2. unbounded work ------------------------------------------------------------------

@pytest.mark.parametrize("item", ["1E99999999", "1B-9999999", "1.5E-99999999", "1E309",
                                  "3E40", "1E-50"])
def test_out_of_range_decimal_constants_are_flagged_c(tmp_path, capsys, item):
    src = tmp_path / "d.dap"
    src.write_text(f"     REL\n     DEC   {item}\n     END\n")
    status, err = run(capsys, "asm", src)
    assert status == 1 and "[C]" in err


def test_huge_b_scale_truncates_to_zero_without_a_flag():
    assert dec_words("1B9999999") == [0]


@pytest.mark.parametrize("x", [2**23, 2**23 + 1, 2**24 - 1, 10**30, 2**40 + 12345, 10**38])
def test_floats_of_2_to_the_23_and_more_are_exact(x):
    """The fraction is the top 23 bits of the integer (truncated), not a binary float's."""
    e = x.bit_length()
    frac23 = x >> (e - 23)
    pattern = ((e + 128) << 23) | frac23
    assert dec_words(f"{x}.") == [pattern >> 16, pattern & 0xFFFF]
    neg = (-pattern) & 0xFFFFFFFF
    assert dec_words(f"-{x}.") == [neg >> 16, neg & 0xFFFF]
    assert Fraction(frac23, 2**23) * 2**e <= x


def test_four_thousand_literals_each_point_at_their_value(tmp_path, capsys):
    values = [(k * 37) % 65536 for k in range(4000)]
    src = tmp_path / "lits.dap"
    src.write_text("     REL\n" + "".join(f"     LDA   ='{v:o}\n" for v in values)
                   + "     END\n")
    assert run(capsys, "asm", src)[0] == 0
    result = assemble([(str(src), src.read_text())])
    memory = {w.location: w.value for w in result.words}
    ldas = [w for w in result.words if w.kind == "mr"]
    assert len(ldas) == 4000 and len(memory) == 4000 + len(set(values))
    for w, v in zip(ldas, values):
        assert memory[w.address] == v


@pytest.mark.parametrize("argv", [["monitor", "{s}"], ["boot", "--ptr", "/dev/zero"],
                                  ["boot", "{z}"]])
def test_endless_tape_files_are_refused(tmp_path, capsys, argv):
    script = tmp_path / "s.txt"
    script.write_text("ptr /dev/zero\nq\n")
    zero = tmp_path / "zero.ptp"
    zero.symlink_to("/dev/zero")
    argv = [a.format(s=script, z=zero) for a in argv]
    if argv[0] == "boot":
        argv += ["--speed", "max", "--keys", "q"]
    ran = run(capsys, *argv)
    assert ran[0] in (0, 2) and "longer than a reel of tape" in ran[1] + ran.out


# --- 3. loads that failed are not run -----------------------------------------------------

def hello_tape(tmp_path):
    from tools.boot import assemble_sources
    from emulator.machine import Machine
    image, _ = assemble_sources([DEMO], Machine())
    build = build_slst(image, start=None, memory_words=8192)
    return build, image.start


def test_a_good_tape_boots(tmp_path, capsys):
    build, start = hello_tape(tmp_path)
    tape = tmp_path / "h.slst"
    tape.write_bytes(build.tape)
    tr = tmp_path / "t.txt"
    status, _ = run(capsys, "boot", tape, "--start", f"'{start:o}", "--speed", "max",
                    "--no-arm", "--keys", "ab", "--transcript", tr)
    assert status == 0 and ">AB" in tr.read_text()


def test_checksum_error_in_block_0_is_not_run(tmp_path, capsys):
    build, start = hello_tape(tmp_path)
    parsed = parse_slst(build.tape)
    data = bytearray(build.tape)
    data[parsed.blocks[0].offset + 5] ^= 0o1             # a data word of block 0
    tape = tmp_path / "bad.slst"
    tape.write_bytes(bytes(data))
    status, err = run(capsys, "boot", tape, "--start", f"'{start:o}", "--speed", "max",
                      "--no-arm", "--keys", "ab")
    assert status == 2 and "checksum error in data block 0" in one_line(err)


def test_a_zero_run_over_the_loader_is_caught_where_the_loader_halted(tmp_path, capsys):
    build, start = hello_tape(tmp_path)
    parsed = parse_slst(build.tape)
    la, n = build.loader_address, LOADER_LENGTH
    words = [(la - 1) & 0xFFFF, (-n) & 0xFFFF]
    block = encode_block(words + [_pal_checksum(len(parsed.blocks), words, n)],
                         [False, True, False])
    data = build.tape[:parsed.end_offset] + bytes(BLOCK_GAP) + block \
        + build.tape[parsed.end_offset:]
    assert parse_slst(data).memory[la] == 0              # a well-formed tape
    tape = tmp_path / "zr.slst"
    tape.write_bytes(data)
    status, err = run(capsys, "boot", tape, "--start", f"'{start:o}", "--speed", "max",
                      "--no-arm", "--keys", "ab")
    assert status == 2
    assert "the loader halted at '" in one_line(err) and "before the end of the tape" in err


# --- 4. tracebacks at the command line ----------------------------------------------------

IMAGES = {
    "octal": "DDP116-IMAGE 1\nMEMORY 020000\nSTART 001000\nORG 001000\n00008\nEND\n",
    "memory": "DDP116-IMAGE 1\nMEMORY 200000\nSTART 001000\nORG 001000\n000000\nEND\n",
    "minus": "DDP116-IMAGE 1\nMEMORY 020000\nSTART 001000\nORG 001000\n-1\nEND\n",
    "underscore": "DDP116-IMAGE 1\nMEMORY 020000\nSTART 001000\nORG 001000\n0_0\nEND\n",
    "start": "DDP116-IMAGE 1\nMEMORY 020000\nSTART 077777\nORG 001000\n000000\nEND\n",
}


@pytest.mark.parametrize("kind", sorted(IMAGES))
def test_malformed_images_get_one_line(tmp_path, capsys, kind):
    img = tmp_path / "p.img"
    img.write_text(IMAGES[kind])
    status, err = run(capsys, "boot", img, "--speed", "max", "--keys", "q")
    assert status == 2 and "p.img" in one_line(err)


def test_a_binary_image_gets_one_line(tmp_path, capsys):
    img = tmp_path / "p.img"
    img.write_bytes(b"\xff\xfe\x00junk")
    status, err = run(capsys, "boot", img, "--keys", "q")
    assert status == 2 and "not text" in one_line(err)


@pytest.mark.parametrize("argv, message", [
    (["boot", "{d}"], "is a directory"),
    (["boot", "--script", "{d}"], "is a directory"),
    (["boot", "--script", "{latin}"], "not text"),
    (["monitor", "{latin}"], "not text"),
    (["monitor", "{d}"], "is a directory"),
    (["asm", "{d}"], "Is a directory"),
    (["boot", "--transcript", "{d}/no/t.txt"], "cannot write --transcript"),
    (["boot", "--trajectory", "{d}/no/t.csv"], "cannot write --trajectory"),
    (["boot", "--ptp", "{d}/no/t.ptp"], "cannot write --ptp"),
    (["boot", "--start", "zz"], "--start: not a number or label"),
    (["boot", "--start", "'777777"], "--start: address '777777 outside memory"),
    (["boot", "--keys", "\\x"], "--keys: bad escape"),
    (["boot", "--memory", "0"], "memory must be one of"),
    (["monitor", "--memory", "0"], "memory must be one of"),
    (["boot", "--time", "0"], "--time 0"),
    (["boot", "--time", "-1"], "--time -1"),
    (["boot", "--time", "nan"], "--time nan"),
    (["boot", "--speed", "nan"], "--speed nan"),
    (["boot", "--speed", "1e-300"], "--speed 1e-300"),
    (["boot", "--no-arm", "--trajectory", "{d}/t.csv"], "not with --no-arm"),
    (["profile", "--top", "-5"], "--top -5: give 1 or more"),
    (["profile", "{latin}", "--output", "{latin}"], "is also an input"),
    (["link", "{d}"], "Is a directory"),
])
def test_bad_files_and_values_get_one_line(tmp_path, capsys, argv, message):
    latin = tmp_path / "latin.txt"
    latin.write_bytes(b"# caf\xe9\nq\n")
    argv = [a.format(d=tmp_path, latin=latin) for a in argv]
    if argv[0] in ("boot", "profile"):
        argv += ["--keys", "q"] if "--keys" not in argv else []
    status, err = run(capsys, *argv)
    assert status == 2 and message in one_line(err)


def test_a_listing_of_a_source_with_any_bytes(tmp_path, capsys):
    src = tmp_path / "p.dap"
    src.write_bytes(b"* \xff\xfe\x80\n     REL\n     LDA   =1  \xff\xff\n     BCI   \xb2,AB\n"
                    b"     VFD   \xb3,1\n     END\n")
    status, err = run(capsys, "asm", src, "--listing", tmp_path / "p.lst", "--xref")
    assert status == 1 and "BCI needs n,text" in err and "VFD width" in err
    assert (tmp_path / "p.lst").read_bytes().count(b"\n") > 5


def test_a_bad_ptp_path_in_the_monitor_is_refused_at_once(tmp_path, capsys):
    script = tmp_path / "s.txt"
    script.write_text(f"ptp {tmp_path}/no/such/x.ptp\nstatus\nq\n")
    ran = run(capsys, "monitor", script)
    out = ran.out
    assert ran[0] == 0 and "?No such file or directory" in out and "paper tape punch: no file" in out


# --- 5. bad values accepted silently ------------------------------------------------------

@pytest.mark.parametrize("line", ["     ORG   '100000", "     BSS   -1",
                                  "     ORG   '77776\n     BSS   3"])
def test_wrapping_addresses_are_flagged(tmp_path, capsys, line):
    src = tmp_path / "w.dap"
    src.write_text(f"     REL\n{line}\n     END\n")
    status, err = run(capsys, "asm", src)
    assert status == 1 and "[V]" in err


@pytest.mark.parametrize("command, message", [
    ("m '1000,'777777", "does not fit in a 16-bit word"),
    ("a '200000", "does not fit in a 16-bit word"),
    ("g '777777", "outside memory"),
    ("break '400000", "outside memory"),
    ("sbi -5", "negative"),
    ("c 2", "C is 0 or 1"),
])
def test_monitor_refuses_values_that_do_not_fit(tmp_path, capsys, command, message):
    script = tmp_path / "s.txt"
    script.write_text(f"{command}\nm '1000\nq\n")
    ran = run(capsys, "monitor", script)
    out = ran.out
    assert ran[0] == 0 and message in out and "?" in out
    assert "'001000: 000000" in out


# --- 6. nothing kept, nothing said ---------------------------------------------------------

@pytest.mark.slow
def test_a_line_that_leaves_the_program_waiting_is_reported(tmp_path, capsys):
    status, err = run(capsys, "boot", "--speed", "max", "--keys", "M A X 99999\nT 5")
    assert status == 3
    assert "without printing the prompt '> '" in one_line(err) and "'T 5'" in err


@pytest.mark.slow
def test_the_object_length_that_does_not_fit_gets_the_slash(tmp_path, capsys):
    tr = tmp_path / "t.txt"
    status, _ = run(capsys, "boot", "--speed", "max", "--keys", "L 71\nT 6", "--transcript", tr)
    assert status == 3 and tr.read_text().endswith("L L:  71\n/")


def test_the_longest_object_that_fits_is_taken(tmp_path, capsys):
    tr = tmp_path / "t.txt"
    assert run(capsys, "boot", "--speed", "max", "--keys", "L 70\nT 6",
               "--transcript", tr)[0] == 0
    assert "HZ -127.00" in tr.read_text()


def sigint_default():
    """A child started from a shell without job control (a background job, some CI
    runners) inherits SIGINT ignored, and Python then installs no Ctrl-C handler:
    give the child the default disposition a user's terminal session has."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def run_stopped(argv, sig, started):
    """ddp116 ARGV in a subprocess, sent ``sig`` once ``started()`` is true."""
    p = subprocess.Popen([sys.executable, "-m", "tools.cli", *map(str, argv)], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         preexec_fn=sigint_default)
    try:
        for _ in range(1200):
            if started() or p.poll() is not None:
                break
            time.sleep(0.1)
        p.send_signal(sig)
        out, err = p.communicate(timeout=120)
    finally:
        p.kill()
    return subprocess.CompletedProcess(argv, p.returncode, out, err)


def grown(path, size=0):
    return lambda: path.exists() and path.stat().st_size > size


@pytest.mark.slow
@pytest.mark.parametrize("sig, status, word", [(signal.SIGINT, 130, "interrupted"),
                                               (signal.SIGTERM, 143, "terminated")])
def test_boot_stopped_keeps_its_transcript_and_says_so(tmp_path, sig, status, word):
    tr = tmp_path / "t.txt"
    p = run_stopped(["boot", "--keys", "T 5\nT 5\nT 5", "--transcript", tr], sig,
                    grown(tr, 25))
    assert p.returncode == status and "Traceback" not in p.stderr
    assert p.stderr.strip().splitlines()[-1] == f"ddp116 boot: {word}"
    assert tr.read_text().startswith("\nMANIPULATOR TTY EXEC\n> ")


PUNCHER = [0o030002,           # OCP '0002: punch power on
           0o024020,           # IRS '20
           0o004020,           # LDA '20
           0o170002,           # OTA '0002 (skips when the frame is taken)
           0o003003,           # JMP *-1
           0o003001]           # JMP '1001: the next frame


@pytest.mark.parametrize("sig, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143),
                                         (signal.SIGKILL, -9)])
def test_monitor_script_stopped_keeps_the_punch(tmp_path, sig, status):
    """Even SIGKILL: the frames are in the file as they are punched, not at q."""
    script = tmp_path / "s.txt"
    out = tmp_path / "out.ptp"
    deposit = "\n".join(f"m '{0o1000 + i:o},'{w:o}" for i, w in enumerate(PUNCHER))
    script.write_text(f"ptp {out}\n{deposit}\ng'1000\nq\n")
    p = run_stopped(["monitor", "--quiet", script], sig, grown(out, 10))
    assert p.returncode == status and "Traceback" not in p.stderr, p.stderr
    frames = out.read_bytes()
    assert len(frames) > 10 and frames[:3] == bytes((1, 2, 3))


@pytest.mark.slow
def test_two_runs_cannot_write_one_transcript(tmp_path):
    tr = tmp_path / "t.txt"
    first = subprocess.Popen([sys.executable, "-m", "tools.cli", "boot", "--speed", "1",
                              "--keys", "T 5", "--transcript", str(tr)], cwd=ROOT,
                             stderr=subprocess.PIPE, text=True)
    try:
        for _ in range(600):
            if tr.exists() and tr.stat().st_size:
                break
            time.sleep(0.1)
        p = subprocess.run([sys.executable, "-m", "tools.cli", "boot", "--speed", "max",
                            "--keys", "T 5", "--transcript", str(tr)], cwd=ROOT,
                           capture_output=True, text=True, timeout=120)
        assert p.returncode == 2 and "being written by another run" in p.stderr
    finally:
        first.send_signal(signal.SIGTERM)
        first.wait(60)
    # the first run's transcript is what it printed until SIGTERM, not emptied by the second
    text, banner = tr.read_text(), "\nMANIPULATOR TTY EXEC\n> "
    assert text and (banner.startswith(text) or text.startswith(banner))


@pytest.mark.slow
def test_a_breaker_trip_is_reported_by_boot(tmp_path, capsys, monkeypatch):
    """A breaker that trips at any motion (its limit lowered): boot says so at the end."""
    from manipulator_model import constants as C
    monkeypatch.setattr(C, "BREAKER", C.BREAKER._replace(trip_amps=0.5))
    status, err = run(capsys, "boot", "--speed", "max", "--keys", "M A X 2 T\nT 5")
    assert status == 3              # the arm never arrives: ASSIST, and 'T 5' waits
    assert "ddp116 boot: the arm's breaker tripped 1 time(s), first at " in one_line(err)
    assert "(last printed: 'ASSIST')" in err


def test_ctrl_c_on_the_terminal_ends_boot_cleanly(tmp_path):
    """Typed on a real terminal (a pty): Ctrl-C ends the session, status 130, the
    terminal settings restored, no traceback."""
    import fcntl
    import pty
    import select
    import termios
    master, slave = pty.openpty()
    before = termios.tcgetattr(slave)
    p = subprocess.Popen([sys.executable, "-m", "tools.cli", "boot", str(DEMO), "--no-arm",
                          "--speed", "max"], cwd=ROOT, stdin=slave, stdout=slave,
                         stderr=slave, start_new_session=True,
                         preexec_fn=lambda: (sigint_default(),
                                             fcntl.ioctl(0, termios.TIOCSCTTY, 0)))
    out = b""

    def read(until, seconds=60):
        nonlocal out
        t0 = time.monotonic()
        while until not in out and time.monotonic() - t0 < seconds:
            if select.select([master], [], [], 0.2)[0]:
                out += os.read(master, 4096)
    try:
        read(b"TYPE A LINE")
        os.write(master, b"\x03")
        assert p.wait(60) == 130
        read(b"interrupted", 5)
        after = termios.tcgetattr(slave)
    finally:
        p.kill()
        os.close(master)
        os.close(slave)
    text = out.decode("ascii", "replace")
    assert "Traceback" not in text and "ddp116 boot: interrupted" in text
    assert after[3] == before[3]                            # cooked mode again


@pytest.mark.parametrize("name", ["/dev/zero", "{d}"])
def test_plot_refuses_what_is_not_a_file(tmp_path, capsys, name):
    pytest.importorskip("matplotlib")
    status, err = run(capsys, "plot", name.format(d=tmp_path), "-o", tmp_path / "p.svg")
    assert status == 2 and "cannot read" in one_line(err)
    assert not (tmp_path / "p.svg").exists()

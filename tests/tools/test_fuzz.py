"""A seeded, bounded fuzz run over the edges of every ``ddp116`` command (issue 13).

Mutated DAP sources for ``asm``, corrupted tapes and images for ``boot``, random monitor
scripts and random option values.  Each case is one seed (the failure names it); a few
seeds run every day, many more under ``slow``.  A case fails on a traceback or an
'internal error' line, on a run over its time (a hang), on an input file changed, on an
exit status the command does not document, on a failed command that leaves an output,
and on a corrupt tape whose load is accepted.
"""
import hashlib
import random
import signal
from contextlib import contextmanager
from pathlib import Path

import pytest

from assembler.linker import write_image
from assembler.slst import build_slst
from emulator.machine import Machine
from tests.assembler.asm_fuzz import prog
from tools.boot import ROOT, BootError, assemble_sources, load_program
from tools.cli import main

QUICK = 6           # seeds per generator in the everyday run
LONG = 150          # more under slow
SECONDS = 30        # any single command: a hang guard, not a speed assertion
DEMO = ROOT / "dap_src" / "demo" / "hello.dap"
SEEDS = [*range(QUICK),
         *(pytest.param(seed, marks=pytest.mark.slow) for seed in range(QUICK, QUICK + LONG))]

NASTY_NUMBERS = ["0", "-1", "'777777", "'100000", "99999999999999999999", "1E99999999",
                 "1B-9999999", "1E309", "$FFFFF", "0x", "'", "-", "+.", "1..2", "\u00b2",
                 "\u0660", "nan", "inf", "1e-300", "-0", "32768", "65536", "'17777"]
JUNK = ["\xff", "\x00", "\t", "\u00e9", "\\", "=", "*", ",", "'", "$", "+", "-", "E", "B",
        " ", "\r", "ORG", "BSS", "END", "FIN", "DEC", "BCI", "VFD"]


class Overtime(BaseException):
    """Raised by the alarm: a command ran over its time."""


@contextmanager
def time_limit(seconds):
    def alarm(signum, frame):
        raise Overtime(f"over {seconds} s")
    old = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def digest(paths):
    return {p: hashlib.sha256(Path(p).read_bytes()).hexdigest() for p in paths
            if Path(p).is_file()}


def ddp116(capsys, argv, inputs, statuses):
    """Run one command line; check the rules; returns (status, stderr)."""
    before = digest(inputs)
    with time_limit(SECONDS):
        status = main([str(a) for a in argv])
    captured = capsys.readouterr()
    for text in (captured.err, captured.out):
        assert "Traceback" not in text and "internal error" not in text, (argv, text)
    assert status in statuses, (argv, status, captured.err)
    assert digest(inputs) == before, f"{argv}: an input changed"
    return status, captured.err


# --- asm: mutated sources ------------------------------------------------------------------

def mutate_text(r: random.Random, text: str) -> str:
    lines = text.split("\n")
    for _ in range(r.choice([0, 1, 1, 2, 3, 6])):            # 0: the good path too
        i = r.randrange(len(lines))
        k = r.random()
        line = lines[i]
        if k < 0.25 and line:
            j = r.randrange(len(line))
            lines[i] = line[:j] + r.choice(JUNK) + line[j + 1:]
        elif k < 0.45:
            j = r.randrange(len(line) + 1)
            lines[i] = line[:j] + r.choice(JUNK + NASTY_NUMBERS) + line[j:]
        elif k < 0.65:
            op = r.choice(["DEC", "OCT", "HEX", "ORG", "BSS", "BES", "BSZ", "DAC", "LDA",
                           "BCI", "VFD", "EQU", "SET", "DBP"])
            lab = r.choice(["", "ZZ", "1A", "A+B"])
            lines[i] = f"{lab:<5}{op:<6}{r.choice(NASTY_NUMBERS)}"
        elif k < 0.75:
            lines.insert(i, lines[r.randrange(len(lines))])
        elif k < 0.85:
            del lines[i]
            lines = lines or [""]
        else:
            lines.insert(i, "     LDA   =" + r.choice(NASTY_NUMBERS))
    return "\n".join(lines)


def check_asm(capsys, tmp_path, seed):
    r = random.Random(seed)
    base = DEMO.read_text() if r.random() < 0.3 else prog(seed)
    src = tmp_path / "f.dap"
    src.write_bytes(mutate_text(r, base).encode("latin-1", "replace"))
    fmt = r.choice(["obj", "slst", "image"])
    out = tmp_path / f"out.{fmt}"
    lst = tmp_path / "f.lst"
    status, _ = ddp116(capsys, ["asm", src, "--format", fmt, "-o", out, "--listing", lst,
                                *(["--xref"] if r.random() < 0.3 else [])],
                       [src], {0, 1, 2})
    assert out.exists() == (status == 0), "an output after an error, or none after success"
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


@pytest.mark.parametrize("seed", SEEDS)
def test_asm_mutated_sources(capsys, tmp_path, seed):
    check_asm(capsys, tmp_path, seed)



# --- boot: corrupted tapes and images --------------------------------------------------------

@pytest.fixture(scope="module")
def hello():
    image, _ = assemble_sources([DEMO], Machine())
    return image, build_slst(image, start=None, memory_words=8192).tape


def corrupt(r: random.Random, data: bytes) -> bytes:
    data = bytearray(data)
    for _ in range(r.randint(1, 4)):
        k = r.random()
        i = r.randrange(len(data))
        if k < 0.4:
            data[i] ^= 1 << r.randrange(8)
        elif k < 0.55:
            data[i] = r.randrange(256)
        elif k < 0.7:
            del data[i:i + r.randint(1, 30)]
        elif k < 0.8:
            data[i:i] = data[r.randrange(len(data)):][:r.randint(1, 40)]
        elif k < 0.9:
            data = data[:i]
        else:
            data[i:i] = bytes(r.randrange(256) for _ in range(r.randint(1, 20)))
        data = data or bytearray(b"\0")
    return bytes(data)


def check_tape(capsys, tmp_path, hello, seed):
    image, tape = hello
    r = random.Random(seed)
    bad = corrupt(r, tape)
    path = tmp_path / "t.slst"
    path.write_bytes(bad)
    start = f"'{image.start:o}"
    ddp116(capsys, ["boot", path, "--start", start, "--no-arm", "--speed", "max",
                    "--keys", "ab", "--time", "20"], [path], {0, 2, 3})
    # the load itself: accepted only if memory is what the good tape loads
    machine = Machine()
    try:
        with time_limit(SECONDS):
            load_program(machine, [path], "keyin")
    except BootError:
        return
    for a, w in image.words.items():
        assert machine.memory[a] == w, f"corrupt load accepted: '{a:o}"


@pytest.mark.parametrize("seed", SEEDS)
def test_boot_corrupted_tapes(capsys, tmp_path, hello, seed):
    check_tape(capsys, tmp_path, hello, seed)



def check_image(capsys, tmp_path, hello, seed):
    r = random.Random(seed)
    text = write_image(hello[0])
    path = tmp_path / "p.img"
    if r.random() < 0.5:
        path.write_bytes(mutate_text(r, text).encode("latin-1", "replace"))
    else:
        path.write_bytes(corrupt(r, text.encode()))
    ddp116(capsys, ["boot", path, "--no-arm", "--speed", "max", "--keys", "ab", "--time", "20"],
           [path], {0, 2, 3})


@pytest.mark.parametrize("seed", SEEDS)
def test_boot_corrupted_images(capsys, tmp_path, hello, seed):
    check_image(capsys, tmp_path, hello, seed)



# --- monitor: random scripts ---------------------------------------------------------------------

TYPED = ["abc", "\\x", "\\r", "\\u12", "q\\r", "\u00e9"]


def monitor_script(r: random.Random, tmp_path: Path, script: Path, tape: Path) -> str:
    tapes = [str(tape), "&" + str(tape), str(tmp_path), "/dev/zero", "/no/such/file", ""]
    outs = [str(script), str(tmp_path), "/no/such/dir/x", str(tmp_path / "out.ptp"),
            str(tmp_path / "out.lpt"), ""]

    def num():
        return r.choice(NASTY_NUMBERS + [str(r.randrange(0o20000)),
                                         f"'{r.randrange(0o200000):o}"])
    words = [
        lambda: f"ptr {r.choice(tapes)}", lambda: f"ptp {r.choice(outs)}",
        lambda: f"lpt {r.choice(outs)}", lambda: f"trace {r.choice(outs + ['off'])}",
        lambda: f"type {r.choice(TYPED)}",
        lambda: f"m {num()},{num()}", lambda: f"m {num()}", lambda: f"m {num()}-{num()}",
        lambda: f"m{num()}", lambda: f"g{num()}", lambda: "g", lambda: "cont",
        lambda: f"s {r.randrange(1, 200)}", lambda: "s", lambda: f"sbi {num()}",
        lambda: f"ss {num()} {num()}", lambda: f"ss{r.randrange(6)} 1",
        lambda: f"{r.choice('abxpc')} {num()}", lambda: r.choice("abxpc"), lambda: "regs",
        lambda: f"break {num()}", lambda: f"unbreak {num()}", lambda: "breaks",
        lambda: "time", lambda: "status", lambda: "help", lambda: "cl",
        lambda: "".join(r.choice(JUNK) for _ in range(r.randrange(1, 8))),
        lambda: f"# {r.choice(JUNK)}", lambda: r.choice(NASTY_NUMBERS),
    ]
    lines = [f"limit {r.randrange(1, 400000)}"]
    lines += [r.choice(words)() for _ in range(r.randint(3, 25))]
    if r.random() < 0.7:
        lines.append("q")
    return "\n".join(lines) + "\n"


def check_monitor(capsys, tmp_path, hello, seed):
    r = random.Random(seed)
    tape = tmp_path / "t.slst"
    tape.write_bytes(hello[1])
    script = tmp_path / "s.txt"
    text = monitor_script(r, tmp_path, script, tape)
    script.write_bytes(text.encode("utf-8") if r.random() < 0.9 else text.encode("latin-1",
                                                                                   "replace"))
    options = []
    if r.random() < 0.3:
        options += ["--memory", r.choice(["4096", "32768", "0", "-1", "5000"])]
    if r.random() < 0.3:
        options += ["--machine", r.choice(["h316", "ddp516", "ddp116"])]
    if r.random() < 0.2:
        options += ["--illegal", "nop"]
    if r.random() < 0.2:
        options += ["--manipulator"]
    ddp116(capsys, ["monitor", "--quiet", *options, script], [script, tape], {0, 2})


@pytest.mark.parametrize("seed", SEEDS)
def test_monitor_random_scripts(capsys, tmp_path, hello, seed):
    check_monitor(capsys, tmp_path, hello, seed)



# --- boot: random option values ---------------------------------------------------------------------

def check_options(capsys, tmp_path, seed):
    r = random.Random(seed)
    src = tmp_path / "hello.dap"
    src.write_bytes(DEMO.read_bytes())
    outs = [str(tmp_path / "t.txt"), str(src), str(tmp_path), str(tmp_path / "no" / "t")]
    choices = {
        "--speed": ["max", "nan", "inf", "-1", "0", "1e-300", "1e300", "x", "1000"],
        "--time": ["nan", "inf", "0", "-1", "1e99", "x", "0.5", "1e-9"],
        "--start": NASTY_NUMBERS + ["'1000"],
        "--memory": ["0", "-5", "4096", "32768", "99999"],
        "--ss": ["0", "1", "5", "x", "4"],
        "--keys": ["ab", "\\x", "\\u", "\\N{x}", "a\\nb", "\u00e9", "\\", ""],
        "--prompt": [">", "", "\u00e9"],
        "--transcript": outs, "--ptp": outs,
        "--ptr": [str(src), str(tmp_path), "/dev/zero", "/no/such"],
        "--load": ["keyin", "direct"],
        "--machine": ["h316", "ddp516"],
    }
    argv = ["boot", src, "--no-arm"]
    for option in r.sample(sorted(choices), r.randint(1, 4)):
        argv += [option, r.choice(choices[option])]
    if "--time" not in argv:
        argv += ["--time", "20"]
    if "--speed" not in argv:
        argv += ["--speed", "max"]
    if "--keys" not in argv:
        argv += ["--keys", "ab"]
    status, _ = ddp116(capsys, argv, [src], {0, 2, 3})
    transcript = Path(outs[0])
    if status == 2:                         # refused: nothing was written to it
        assert not transcript.exists() or transcript.stat().st_size == 0


@pytest.mark.parametrize("seed", SEEDS)
def test_boot_random_options(capsys, tmp_path, seed):
    check_options(capsys, tmp_path, seed)


"""The ddp116 command itself: usage, version, help texts, staying on the keyboard."""
import contextlib
import os
import pty
import select
import subprocess
import sys
import time

import pytest

from tools.boot import ROOT
from tools.cli import SUBCOMMANDS, main

DDP116 = [sys.executable, "-m", "tools.cli"]


def test_bare_ddp116_prints_usage_and_exits_2():
    run = subprocess.run(DDP116, capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 2 and run.stdout == ""
    assert run.stderr.startswith("usage: ddp116 SUBCOMMAND")
    assert all(f"  {name} " in run.stderr for name in SUBCOMMANDS)


def test_version(capsys):
    from importlib.metadata import version
    assert main(["--version"]) == 0
    assert capsys.readouterr().out == f"ddp116 {version('ddp116')}\n"


@pytest.mark.parametrize("name", list(SUBCOMMANDS))
def test_help_texts_have_no_raw_backticks(name, capsys):
    with pytest.raises(SystemExit) as e:
        main([name, "--help"])
    assert e.value.code == 0
    text = capsys.readouterr().out
    assert "`" not in text and text.startswith(f"usage: ddp116 {name}")


def test_help_says_how_to_reach_the_monitor_and_quit(capsys):
    with pytest.raises(SystemExit):
        main(["boot", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "Ctrl-E leaves the teletype for the console monitor" in text
    assert "cont returns to the teletype, q quits" in text
    with pytest.raises(SystemExit):
        main(["monitor", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "q (or exit) quits" in text and "Ctrl-E stops it" in text


def _read_until(fd, text, timeout=60.0):
    got = b""
    end = time.monotonic() + timeout
    while text.encode() not in got.replace(b"\r", b""):
        left = end - time.monotonic()
        assert left > 0, f"no {text!r} in {got!r}"
        if select.select([fd], [], [], left)[0]:
            try:
                got += os.read(fd, 1024)
            except OSError:
                break
    return got.decode().replace("\r", "")


@contextlib.contextmanager
def on_a_terminal(*args):
    """ddp116 ARGS on a pseudo-terminal; yields its master side.  The session must end
    with Ctrl-E and q, exit status 0."""
    master, slave = pty.openpty()
    proc = subprocess.Popen(DDP116 + list(args), stdin=slave, stdout=slave, stderr=slave,
                            cwd=ROOT)
    os.close(slave)
    try:
        yield master
        os.write(master, b"\x05")                   # Ctrl-E: the console monitor
        _read_until(master, "MON> ")
        os.write(master, b"q\n")
        assert proc.wait(timeout=60) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
        os.close(master)


def test_stay_on_the_keyboard_after_the_keys():
    """boot --keys ... --stay on a terminal: the scripted line, then the user's keys."""
    with on_a_terminal("boot", "--speed", "max", "--keys", "T 5", "--stay") as master:
        assert "X 0.00  Y 0.00  Z 0.00\n> " in _read_until(master, "Z 0.00\n> ")
        os.write(master, b"T 6\r")
        assert "HX " in _read_until(master, "R 0.00\n> ")


def test_boot_monitor_labels_clear_asks_and_restart(tmp_path):
    """Ctrl-E in boot: labels where addresses go, clear asks first, restart runs again."""
    def monitor(line, until="MON> "):
        os.write(master, line.encode() + b"\n")
        return _read_until(master, until)
    with on_a_terminal("boot", "--speed", "max") as master:
        _read_until(master, "EXEC\n> ")
        os.write(master, b"\x05")
        _read_until(master, "MON> ")
        text = monitor("e -m TTYX-TTYX+1")          # a label, and LABEL+n
        assert text.splitlines()[1].startswith("'001000  ") and " TTYX " in text
        assert len(text.splitlines()) == 4            # the command, two words, the prompt
        # OUT1 is its return-address word (JST): its first instruction is OUT1+1
        assert monitor("break OUT1+1").endswith("MON> ")
        assert "(OUT1+1)" in monitor("breaks")
        assert "clear? [y/N] " in monitor("clear", until="[y/N] ")
        monitor("n")                                   # not cleared: the program goes on
        monitor("cont", until="cont\n")
        time.sleep(0.5)                                # the terminal back in raw mode
        os.write(master, b"T 5\r")                     # typing the answer calls OUT1
        assert "breakpoint" in _read_until(master, "MON> ")
        monitor("unbreak OUT1+1")
        monitor(f"trace {tmp_path / 'trace.txt'}")
        os.write(master, b"cont\n")
        assert "X 0.00  Y 0.00  Z 0.00\n> " in _read_until(master, "Z 0.00\n> ")
        os.write(master, b"\x05")
        _read_until(master, "MON> ")
        monitor("trace off")
        trace = (tmp_path / "trace.txt").read_text().splitlines()
        assert any(line.endswith("  OUT1+1") for line in trace)      # labels in the trace
        os.write(master, b"restart\n")
        assert "MANIPULATOR TTY EXEC\n> " in _read_until(master, "EXEC\n> ")

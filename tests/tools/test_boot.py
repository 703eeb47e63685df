"""`ddp116 boot` end to end: assemble, key-in load, run scripted on the teletype."""
import pytest

from tools.boot import ROOT
from tools.cli import main

DEMO = str(ROOT / "dap_src" / "demo" / "hello.dap")


def test_demo_program_boots_and_echoes(tmp_path, capsys):
    tr = tmp_path / "t.txt"
    assert main(["boot", DEMO, "--speed", "max", "--keys", "abc\\nx y",
                 "--transcript", str(tr)]) == 0
    text = tr.read_text()
    assert text == ("\nDDP-116 READY ON THE EMULATOR.  TYPE A LINE, THEN RETURN.   \n"
                    ">ABC\n>X Y\n>")


def test_direct_load_gives_the_same_dialogue(tmp_path):
    a, b = tmp_path / "a.txt", tmp_path / "b.txt"
    main(["boot", DEMO, "--speed", "max", "--keys", "q", "--transcript", str(a)])
    main(["boot", DEMO, "--speed", "max", "--load", "direct", "--keys", "q",
          "--transcript", str(b)])
    assert a.read_text() == b.read_text()


def test_a_users_own_dap_program(tmp_path):
    src = tmp_path / "p.dap"
    src.write_text("* PRINT AN X AND HALT\n     REL\nSTRT OCP   '0104\n     LDA   X\n"
                   "     OTA   '0004\n     JMP   *-1\n     HLT\nX    OCT   330\n     END   STRT\n")
    tr = tmp_path / "t.txt"
    assert main(["boot", str(src), "--speed", "max", "--no-arm", "--transcript", str(tr)]) == 0
    assert tr.read_text() == "X"


@pytest.mark.parametrize("args, message", [
    (["/no/such.ptp"], "no such file"),
    (["--speed", "fast"], "--speed takes a number or max"),
    (["--ss", "7"], "sense switch '7'"),
])
def test_bad_arguments_get_a_message(args, message, capsys):
    assert main(["boot", "--keys", "", *args]) == 2
    assert message in capsys.readouterr().err


def test_assembly_errors_are_reported_with_file_and_line(tmp_path, capsys):
    src = tmp_path / "bad.dap"
    src.write_text("* BAD\n     FOO   1\n     END\n")
    assert main(["boot", str(src), "--keys", ""]) == 2
    err = capsys.readouterr().err
    assert "assembly failed" in err and "bad.dap:2:" in err

"""docs/dap16.md: the worked hello example is the real file and does what it says,
run the way the document tells a user to."""
import re
import shlex

from tools.boot import ROOT
from tools.cli import main

DOC = (ROOT / "docs" / "dap16.md").read_text()
HELLO = (ROOT / "dap_src" / "demo" / "hello.dap").read_text().splitlines()


def test_the_listing_in_the_document_is_the_demo_source():
    block = DOC.split("    * HELLO", 1)[1].split("\n\n", 1)[0]
    shown = [("* HELLO" + block).splitlines()[0]] + [ln[4:] for ln in block.splitlines()[1:]]
    stripped = [ln.rstrip() for ln in HELLO]
    for line in shown:
        if line.strip() != "...":
            assert line.rstrip() in stripped, line


def test_the_commands_of_the_document_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dap_src" / "demo").mkdir(parents=True)
    (tmp_path / "dap_src" / "demo" / "hello.dap").write_text("\n".join(HELLO) + "\n")
    commands = re.findall(r"^    tools/ddp116 (.*?)(?:\s+#.*)?$", DOC, re.M)
    assert len(commands) == 5
    for cmd in commands:
        args = shlex.split(cmd)
        if args[0] == "boot":
            args += ["--speed", "max", "--transcript", "t.txt"]
            if "--keys" not in args:
                args += ["--keys", "HI THERE"]
        assert main(args) == 0, cmd
        if args[0] == "boot":
            shown = DOC.split("Typed `HI THERE`, it prints\n\n", 1)[1].split("\n\n", 1)[0]
            expected = [ln[4:] for ln in shown.splitlines()]
            got = [ln.rstrip() for ln in (tmp_path / "t.txt").read_text().splitlines()[1:]]
            assert got == expected, cmd

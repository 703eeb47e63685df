"""The README's automatic-mode example ("Recording and replaying a task") is real:
each `$ tools/ddp116 ...` line is run (in a scratch folder) and what it prints must
be the README's lines that follow it."""
import shlex

import pytest

from tools.boot import ROOT
from tools.cli import main


def readme_session():
    text = (ROOT / "README.md").read_text()
    block = text.split("### Recording and replaying a task", 1)[1].split("\n\n", 2)[2]
    steps = []
    for line in block.split("\n"):
        if line.strip() and not line.startswith("    "):
            break                                 # the paragraph after the block
        if line.startswith("    $ "):
            steps.append((shlex.split(line[6:]), []))
        else:
            steps[-1][1].append(line[4:].rstrip())
    for _, want in steps:
        while want and want[-1] == "":
            want.pop()
    return steps


def test_the_example_is_found():
    steps = readme_session()
    assert [s[0][:2] for s in steps] == [["tools/ddp116", "boot"], ["tools/ddp116", "tape"],
                                         ["tools/ddp116", "boot"]]


@pytest.mark.slow
def test_readme_automatic_mode_example_is_real(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    for argv, want in readme_session():
        capsys.readouterr()
        assert main(argv[1:]) == 0
        got = [ln.rstrip() for ln in capsys.readouterr().out.split("\n")]
        if argv[1] == "boot" and "--ptp" in argv:
            assert want == []                # the recording: its dialogue is not shown
            continue
        while got and got[-1] == "":
            got.pop()
        assert got == want

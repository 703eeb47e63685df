"""ddp116 link and boot take object tapes punched by the original DAP-16 Mod 2 (run on
the emulator from ../shared/tapes): the same image as our own tape, and it runs."""
import pytest

import asm_oracle
from tools.boot import ROOT
from tools.cli import main

pytestmark = pytest.mark.slow            # DAP prints its listing at 10 characters/s

HELLO = ROOT / "dap_src" / "demo" / "hello.dap"


@pytest.fixture(scope="module")
def original_tape(tmp_path_factory):
    if not asm_oracle.available():
        pytest.skip("the original DAP-16 tape is not in ../shared/tapes")
    _, tape = asm_oracle.run_dap(HELLO.read_text())
    assert tape
    path = tmp_path_factory.mktemp("dap") / "hello-dap16.obj"
    path.write_bytes(tape)
    return path


def test_link_the_original_tape_gives_our_image(original_tape, tmp_path, capsys):
    theirs, ours = tmp_path / "theirs.img", tmp_path / "ours.img"
    assert main(["link", str(original_tape), "--format", "image", "-o", str(theirs),
                 "--map", str(tmp_path / "theirs.map")]) == 0
    assert main(["asm", str(HELLO), "--format", "image", "-o", str(ours)]) == 0
    # the same words and start; our image also keeps the labels of the source
    assert [ln for ln in theirs.read_text().splitlines()] == \
        [ln for ln in ours.read_text().splitlines() if not ln.startswith("LABEL ")]
    assert "*START 001000" in (tmp_path / "theirs.map").read_text()


def test_boot_the_original_tape(original_tape, tmp_path):
    tr = tmp_path / "t.txt"
    assert main(["boot", str(original_tape), "--speed", "max", "--keys", "HI",
                 "--transcript", str(tr)]) == 0
    assert tr.read_text().splitlines()[1:] == [
        "DDP-116 READY ON THE EMULATOR.  TYPE A LINE, THEN RETURN.   ", ">HI", ">"]

"""asm, link and boot agree: each source file its own program, object tapes linked
with a load map, boot runs what asm makes, labels wherever an address goes.  Every
test goes through the command line as a user types it."""
import subprocess
import sys

import pytest

from tools.boot import DEFAULT_PROGRAM, ROOT
from tools.cli import main

DEMO = str(ROOT / "dap_src" / "demo" / "hello.dap")
FILES = [str(p) for p in DEFAULT_PROGRAM]
T5 = ("\nMANIPULATOR TTY EXEC\n> T 5\nSP 0.00  EP 0.00  WP 0.00  SR 0.00\n"
      "X 0.00  Y 0.00  Z 0.00\n> ")
HELLO = "\nDDP-116 READY ON THE EMULATOR.  TYPE A LINE, THEN RETURN.   \n>HI\n>"


def boot_transcript(tmp_path, *args):
    tr = tmp_path / "transcript.txt"
    assert main(["boot", *args, "--speed", "max", "--transcript", str(tr)]) == 0
    return tr.read_text()


def test_asm_of_the_programs_own_files_links(tmp_path, capsys):
    """Each file is its own program: slst, image and map of all nine files."""
    slst, img, mp = tmp_path / "p.slst", tmp_path / "p.img", tmp_path / "p.map"
    assert main(["asm", *FILES, "--format", "slst", "-o", str(slst), "--map", str(mp)]) == 0
    assert main(["asm", *FILES, "--format", "image", "-o", str(img)]) == 0
    text = mp.read_text()
    assert "*START 001000" in text and "TTYX   001000" in text
    # labels that are no entry names are in the map and the image too
    assert "#  EXLP " in text or "# labels" in text
    labels = [ln.split()[1] for ln in text.splitlines() if ln.startswith("#  ") and
              len(ln.split()) == 3]
    assert len(labels) > 100
    image_text = img.read_text()
    assert f"LABEL {labels[0]} " in image_text
    assert boot_transcript(tmp_path, str(slst), "--keys", "T 5", "--prompt", "> ") == T5
    assert boot_transcript(tmp_path, str(img), "--keys", "T 5", "--prompt", "> ") == T5


def test_link_object_tapes_gives_what_asm_gives(tmp_path, capsys):
    objs = []
    for f in FILES:
        out = tmp_path / (f.rsplit("/", 1)[1][:-4] + ".obj")
        assert main(["asm", f, "-o", str(out)]) == 0
        objs.append(str(out))
    linked, direct = tmp_path / "l.slst", tmp_path / "d.slst"
    assert main(["link", *objs, "-o", str(linked), "--map", "-"]) == 0
    out = capsys.readouterr().out
    assert "TTYX   001000" in out and "LC" in out.split()
    assert main(["asm", *FILES, "--format", "slst", "-o", str(direct)]) == 0
    assert linked.read_bytes() == direct.read_bytes()
    # the same, from one object tape holding all nine programs
    together = tmp_path / "all.obj"
    assert main(["asm", *FILES, "-o", str(together)]) == 0
    assert main(["link", str(together), "-o", str(tmp_path / "t.slst")]) == 0
    assert (tmp_path / "t.slst").read_bytes() == direct.read_bytes()


def test_link_reports_an_unresolved_name(tmp_path, capsys):
    one = tmp_path / "ttyx.obj"
    assert main(["asm", FILES[0], "-o", str(one)]) == 0
    assert main(["link", str(one)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("ddp116 link: unresolved external names") and "\n" == err[-1]
    assert err.count("\n") == 1


def test_boot_an_object_tape(tmp_path):
    obj = tmp_path / "hello.obj"
    assert main(["asm", DEMO, "-o", str(obj)]) == 0
    assert boot_transcript(tmp_path, str(obj), "--keys", "hi") == HELLO


def test_boot_a_tape_that_starts_itself(tmp_path):
    tape = tmp_path / "hello.slst"
    assert main(["asm", DEMO, "--format", "slst", "-o", str(tape)]) == 0
    assert boot_transcript(tmp_path, str(tape), "--keys", "hi") == HELLO


def test_boot_refuses_an_unknown_file_type_by_name(tmp_path, capsys):
    odd = tmp_path / "hello.txt"
    odd.write_text("hello")
    assert main(["boot", str(odd), "--keys", ""]) == 2
    err = capsys.readouterr().err
    assert err == (f"ddp116 boot: {odd}: unknown file type '.txt'; boot takes .dap sources, "
                   ".obj object tapes, a .ptp/.slst tape or an .img image\n")


def test_start_takes_a_label(tmp_path, capsys):
    # GET waits for a key without the greeting: the run starts at a label of the source
    assert boot_transcript(tmp_path, DEMO, "--start", "GET", "--keys", "ab") == "AB\n>"
    assert main(["boot", DEMO, "--start", "NOWHERE", "--keys", ""]) == 2
    assert "--start: not a number or label: 'NOWHERE'" in capsys.readouterr().err


def test_memory_sizes_in_k(tmp_path, capsys):
    assert boot_transcript(tmp_path, DEMO, "--machine", "h316", "--memory", "32K",
                           "--keys", "hi") == HELLO
    with pytest.raises(SystemExit):
        main(["boot", DEMO, "--memory", "32Q"])
    assert "memory size '32Q': words (8192) or K (8K, 32K)" in capsys.readouterr().err


def test_piped_standard_input_is_typed_like_keys():
    run = subprocess.run([sys.executable, "-m", "tools.cli", "boot", "--speed", "max"],
                         input="T 5\n", capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout == T5 + "\n"


def test_profile_table_on_its_own_line(tmp_path, capsys):
    assert main(["profile", DEMO, "--keys", "ab", "--transcript", str(tmp_path / "t")]) == 0
    out = capsys.readouterr().out
    assert "\n>AB\n>\nroutine " in out

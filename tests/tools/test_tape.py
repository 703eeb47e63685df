"""``ddp116 tape`` and tools/tasktape.py: the block format of docs/tape.md."""
import pytest

from tools import tasktape as tt
from tools.cli import main

TASK = """\
# a small task
hand X 10 Y -3 Z -60 W 30 R 0
manip X 5 Y 0 Z 0 W 0 R 0 S 20 E 0   # L order
grip T 4 0.5
grip 1
vector 7.5
wait 2
origin X 0 Y 0 Z 0
relhand X 1 Y 2.25 Z -3 W 30.5 R -90
deleted tty
ignore
tty
"""


def make(tmp_path, text, name="task"):
    src = tmp_path / f"{name}.txt"
    src.write_text(text)
    out = tmp_path / f"{name}.ptp"
    assert main(["tape", "make", str(src), "-o", str(out)]) == 0
    return out


def listing(capsys, path):
    capsys.readouterr()
    rc = main(["tape", "list", str(path)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_frames_of_one_block_are_as_documented():
    b = tt.parse_line("vector 7.5")
    # start, flag 6, count 1, 7.5 in = 960 = '1700, checksum -(6+1+960), delete frame
    cs = -(6 + 1 + 960) & 0xFFFF
    assert tt.block_bytes(b) == bytes([0o201, 6, 1, 0o3, 0o300, cs >> 8, cs & 0o377, 0])
    assert tt.tape_bytes([b]) == bytes(20) + tt.block_bytes(b) + bytes(20)


def test_words_are_the_program_buffers_scaling():
    h = tt.parse_line("hand X 10 Y -3 Z -60 W 30 R -90")
    assert h.words == (1280, -384 & 0xFFFF, -7680 & 0xFFFF, 683, -2048 & 0xFFFF)
    m = tt.parse_line("manip Z 1 Y 2 X 3 E 45 S 90 R 180 W -45")
    assert m.words == (2048, 1024, -1024 & 0xFFFF, 4096, 384, 256, 128)   # FMV order
    assert tt.parse_line("grip T 4 0.5").words == (4, 64)
    assert tt.parse_line("grip 7").words == (7, 128)
    assert [k.flag for k in tt.KINDS] == list(range(1, 10))


def test_list_prints_what_make_reads_and_make_again_gives_the_same_tape(tmp_path, capsys):
    tape = make(tmp_path, TASK)
    rc, out, err = listing(capsys, tape)
    assert rc == 0 and err == ""
    lines = out.splitlines()
    assert [ln.split("#")[0].rstrip() for ln in lines] == [
        ln.split("#")[0].strip() for ln in TASK.splitlines()[1:]]
    assert lines[0].endswith("# block 1, flag 1, checksum ok")
    assert lines[8].endswith("# block 9, flag 8, checksum ok, deleted (ignored)")
    again = make(tmp_path, out, "again")
    assert again.read_bytes() == tape.read_bytes()


@pytest.mark.parametrize("unit", ["in", "deg"])
def test_every_word_lists_as_a_number_that_converts_back(unit):
    for w in range(0, 0x10000, 7):
        if w == 0x8000:
            continue
        assert tt.to_word(tt.to_text(w, unit), unit) == w


def test_ignore_punches_over_the_delete_frame(tmp_path, capsys):
    tape = make(tmp_path, "wait 1\nvector 2\ntty\n")
    before = tape.read_bytes()
    assert main(["tape", "ignore", str(tape), "2"]) == 0
    after = tape.read_bytes()
    diff = [i for i in range(len(before)) if before[i] != after[i]]
    assert len(diff) == 1 and after[diff[0]] == 0o377
    assert diff[0] == 20 + 8 + 7       # leader, the wait block, then vector's 8th frame
    rc, out, _ = listing(capsys, tape)
    assert out.splitlines()[1].startswith("deleted vector 2 ")
    assert main(["tape", "ignore", str(tape), "4"]) == 1
    assert "no block 4 (the tape has 3)" in capsys.readouterr().err


def test_a_bad_checksum_is_listed_as_such(tmp_path, capsys):
    tape = make(tmp_path, "wait 1\nvector 2\n")
    data = bytearray(tape.read_bytes())
    data[20 + 8 + 4] ^= 1            # a data frame of block 2
    tape.write_bytes(bytes(data))
    rc, out, _ = listing(capsys, tape)
    assert rc == 0
    assert out.splitlines()[1].endswith("# block 2, flag 6, CHECKSUM BAD")


@pytest.mark.parametrize("cut, where", [(20 + 8 + 2, "in its flag and count"),
                                        (20 + 8 + 5, "in its data, checksum")])
def test_a_torn_tape_gets_the_frame_offset(tmp_path, capsys, cut, where):
    tape = make(tmp_path, "wait 1\nvector 2\n")
    tape.write_bytes(tape.read_bytes()[:cut])
    rc, out, err = listing(capsys, tape)
    assert rc == 1
    assert out.startswith("wait 1 ")                    # the good block first
    assert err == (f"{tape}: frame {cut}: tape ends inside block 2 (started at frame "
                   f"28) {where}" + ("" if "flag" in where else " and delete frame") + "\n")


def test_a_foreign_tape_and_a_bad_flag_or_count(tmp_path, capsys):
    f = tmp_path / "text.ptp"
    f.write_bytes(b"\0\0HELLO")
    rc, _, err = listing(capsys, f)
    assert rc == 1 and err.startswith(f"{f}: frame 2: frame '110 where")
    f.write_bytes(bytes([0o201, 12, 0, 0, 0, 0]))
    assert listing(capsys, f)[2] == f"{f}: frame 1: block 1: flag 12 is not one of 1-9\n"
    f.write_bytes(bytes([0o201, 6, 2, 0, 0, 0, 0, 0, 0, 0]))
    assert listing(capsys, f)[2] == f"{f}: frame 2: block 1: count 2, a vector block has 1\n"


@pytest.mark.parametrize("line, message", [
    ("jump 3", "unknown block 'jump'"),
    ("hand X 1 Y 2 Z 3 W 4", "hand: missing R"),
    ("hand X 1 X 2 Y 1 Z 1 W 1 R 1", "hand: X given twice"),
    ("manip Q 1", "manip: no axis 'Q'"),
    ("vector 1O", "'1O' is not a number"),
    ("vector 300", "300 is out of range (at most 255.99 in either way)"),
    ("wait -1", "-1: a time must not be negative"),
    ("grip 9", "grip code '9': one of 0-8"),
    ("grip T 4", "grip takes a code 0-8, or T"),
    ("tty 3", "tty takes no values"),
    ("deleted", "'deleted' needs a block"),
])
def test_task_errors_name_file_and_line(tmp_path, capsys, line, message):
    src = tmp_path / "t.txt"
    src.write_text("# first\n\nwait 1\n" + line + "\n")
    assert main(["tape", "make", str(src)]) == 1
    err = capsys.readouterr().err
    assert err.startswith(f"{src}:4: {message}") and err.count("\n") == 1
    assert not (tmp_path / "t.ptp").exists()


def test_missing_or_unreadable_files_get_one_line(tmp_path, capsys):
    assert main(["tape", "list", str(tmp_path / "nope.ptp")]) == 1
    assert capsys.readouterr().err == f"{tmp_path / 'nope.ptp'}: no such file\n"
    bad = tmp_path / "bin.txt"
    bad.write_bytes(b"\xff\xfe")
    assert main(["tape", "make", str(bad)]) == 1
    assert capsys.readouterr().err.startswith(f"{bad}: not a text file")
    assert main(["tape", "ignore", str(tmp_path), "1"]) == 1
    assert "is a directory" in capsys.readouterr().err

"""The console monitor for SIMH hands, through `ddp116 monitor SCRIPT` as a user runs it:
e/examine, d/deposit, e -m disassembly, show, set, help CMD, exit; a script whose
program waits for a key that can never come stops instead of running the clock out."""
from tools.cli import main


def run_script(tmp_path, capsys, text, *options):
    script = tmp_path / "s.txt"
    script.write_text(text)
    assert main(["monitor", "--quiet", *options, str(script)]) == 0
    return capsys.readouterr().out


def test_deposit_examine_disassemble(tmp_path, capsys):
    out = run_script(tmp_path, capsys, "d 1000 141240\nd 1001 101040\ndeposit 1002 4123\n"
                     "e 1000-1001\nexamine 1002\ne -m 1000-1002\nd a 17\ne a\n",
                     "--machine", "h316")
    assert out.splitlines() == [
        "'001000: 141240", "'001001: 101040", "'001002: 004123",
        "'001000  141240         ICR", "'001001  101040         SNZ",
        "'001002  004123         LDA '123",
        "A: 0x000f '000017 0.000.000.000.001.111"]


def test_disassembly_marks_what_the_116_lacks(tmp_path, capsys):
    out = run_script(tmp_path, capsys, "d 1000 141240\ndis 1000\n")
    assert out == "'001000  141240         ICR                 ; not on the ddp116\n"


def test_show_set_help_exit(tmp_path, capsys):
    out = run_script(tmp_path, capsys, "set ss2 on\nshow\nshow cpu\nhelp e\n"
                     "help frob\nexit\ne 0\n")
    lines = out.splitlines()
    assert "SS -2--" in lines[0]
    assert lines[1] == "ddp116, 8192 words (8K), 1.72 us cycle"
    assert lines[3] == ("e [-m] ADDR[-ADDR] | e REG: SIMH: examine memory (-m: disassembled) "
                        "or a register; numbers octal")
    assert lines[4] == "?no command 'frob' (help lists them)"
    assert len(lines) == 5                      # exit: nothing after it runs


def test_a_script_waiting_for_a_key_that_cannot_come_stops(tmp_path, capsys):
    # OCP '0004 (input mode), INA '1004 / JMP *-1: wait for a key; no limit set
    out = run_script(tmp_path, capsys, "d 1000 030004\nd 1001 131004\nd 1002 003001\n"
                     "g'1000\ntime\n")
    lines = out.splitlines()
    assert lines[0] == "stopped: waiting for input at '001001"
    assert lines[1].startswith("1162792 half-cycles = 1.000001 s machine time")


def test_a_key_typed_before_is_read(tmp_path, capsys):
    # the same loop with a key queued by the script: it is read (the ASR-33 has no lower
    # case), the program halts
    out = run_script(tmp_path, capsys, "d 1000 030004\nd 1001 131004\nd 1002 003001\n"
                     "d 1003 0\ntype x\ng'1000\ne a\n")
    # the teletype prints the key itself (local copy), then e a shows what was read
    assert out.splitlines() == ["X", "A: 0x00d8 '000330 0.000.000.011.011.000"]

"""Device timing on the shared machine clock, and idle-loop skipping being exact."""
import pytest

from emulator.devices.tape import TapeImage
from emulator.machine import Machine

OCP, SKS, INA, OTA = 0o030000, 0o070000, 0o130000, 0o170000
LDA, STA, IRS, JMP = 0o004000, 0o010000, 0o024000, 0o002000
CUR, IDX, HLT = 0o001000, 0o040000, 0


def print_program(n):
    """Print n characters from '300: OCP '104; loop LDA '300,1; OTA '4; JMP *-1; IRS ..."""
    return [OCP | 0o104,             # 1000
            0o140040, STA | 0,       # 1001 CRA; STA 0
            LDA | IDX | 0o300,       # 1003
            OTA | 0o004,             # 1004
            JMP | CUR | 0o004,       # 1005 JMP *-1
            IRS | 0,                 # 1006 IRS 0
            IRS | 0o200,             # 1007 IRS COUNT
            JMP | CUR | 0o003,       # 1010 JMP LOOP
            HLT]


def run_printer(n, idle_skip=True, model="ddp116"):
    m = Machine(model, idle_skip=idle_skip)
    m.deposit(0o1000, print_program(n))
    m.deposit(0o300, [0o301 + (i % 26) for i in range(n)])
    m.deposit(0o200, [(-n) & 0xFFFF])
    m.cpu.p = 0o1000
    assert m.cpu.run(10**10) == "HLT"
    return m


@pytest.mark.parametrize("model", ["ddp116", "h316"])
def test_teletype_prints_ten_characters_per_second(model):
    m = run_printer(20, model=model)
    assert bytes(m.asr.printed) == b"ABCDEFGHIJKLMNOPQRST"
    # 19 full character times between the first and last OTA, plus a little code
    assert 1.9 < m.seconds < 1.9 + 0.001


def test_idle_skipping_keeps_cycle_counts_identical():
    a = run_printer(12, idle_skip=True)
    b = run_printer(12, idle_skip=False)
    assert a.cpu.cycles == b.cpu.cycles
    assert a.cpu.instructions == b.cpu.instructions
    assert a.memory == b.memory
    assert b.cpu.instructions > 100_000      # the loop really ran without skipping


def keyboard_program():
    """Input mode, read 3 keys with INA '1004 / JMP *-1, store at '300.."""
    return [OCP | 0o004, 0o140040, STA | 0,
            INA | 0o1004, JMP | CUR | 0o003,   # 1003, 1004
            STA | IDX | 0o300, IRS | 0, IRS | 0o200, JMP | CUR | 0o003, HLT]


@pytest.mark.parametrize("idle_skip", [True, False])
def test_keyboard_delivers_keys_at_ten_per_second_with_bit_8_set(idle_skip):
    m = Machine("ddp116", idle_skip=idle_skip)
    m.deposit(0o1000, keyboard_program())
    m.deposit(0o200, [(-3) & 0xFFFF])
    m.asr.type("ab\n")
    m.cpu.p = 0o1000
    assert m.cpu.run(10**10) == "HLT"
    assert m.examine(0o300, 3) == [0o301, 0o302, 0o215]
    assert 0.3 <= m.seconds < 0.301


def test_the_asr_prints_every_key_as_it_is_typed():
    """Local copy: a program that only reads keys still gets them on paper, once."""
    m = Machine("ddp116")
    m.deposit(0o1000, keyboard_program())
    m.deposit(0o200, [(-3) & 0xFFFF])
    m.asr.type("ab\n")
    m.cpu.p = 0o1000
    assert m.cpu.run(10**10) == "HLT"
    assert bytes(m.asr.printed) == b"AB\r"


def read_then_print_program():
    """Input mode, read one key; output mode, print '*' and halt.  '300 = the key."""
    return [OCP | 0o004,
            INA | 0o1004, JMP | CUR | 0o001,   # 1001, 1002
            STA | 0o300,
            OCP | 0o104,
            LDA | 0o301, OTA | 0o004, JMP | CUR | 0o006,   # 1005-1007
            OCP | 0o004,
            INA | 0o1004, JMP | CUR | 0o011,   # 1011, 1012
            STA | 0o302, HLT]


def test_output_waits_while_a_typed_ahead_key_prints_and_the_key_is_kept():
    """The second key is typed the moment the first is read; the program's '*'
    waits for its copy (one character time); the interface, in output mode, missed
    the key, so it is sent again (not printed again) once '*' is out and input mode
    is back."""
    m = Machine("ddp116")
    m.deposit(0o1000, read_then_print_program())
    m.deposit(0o301, [0o252])
    m.asr.type("XY")
    m.cpu.p = 0o1000
    assert m.cpu.run(10**10) == "HLT"
    assert bytes(m.asr.printed) == b"XY*"
    assert m.examine(0o300, 3) == [0o330, 0o252, 0o331]
    # X 0.1 s, Y's copy 0.1 s, '*' 0.1 s, Y sent again 0.1 s
    assert 0.4 <= m.seconds < 0.401
    assert not m.asr.keys_pending


def test_input_mode_again_does_not_drop_a_key():
    m = Machine("ddp116")
    m.asr.ocp(0, 4)
    m.asr.type("K")
    m.clock.now = m.clock.next_time
    m.clock.run_due()
    assert m.asr.ready
    m.asr.ocp(0, 4)                          # as SIMH: no change in input mode
    assert m.asr.ina(0, 4) == 0o313


def reader_program(n):
    return [OCP | 0o001, 0o140040, STA | 0,
            INA | 0o1001, JMP | CUR | 0o003,
            STA | IDX | 0o300, IRS | 0, IRS | 0o200, JMP | CUR | 0o003,
            OCP | 0o101, HLT]


def test_reader_reads_300_frames_per_second_and_keeps_a_frame_across_stop():
    m = Machine("ddp116")
    m.ptr.mount(TapeImage(bytes(range(1, 31))))
    m.deposit(0o1000, reader_program(30))
    m.deposit(0o200, [(-30) & 0xFFFF])
    m.cpu.p = 0o1000
    assert m.cpu.run(10**10) == "HLT"
    assert m.examine(0o300, 30) == list(range(1, 31))
    assert 0.1 <= m.seconds < 0.101


def test_reader_buffer_survives_stop_and_start():
    m = Machine("ddp116")
    m.ptr.mount(TapeImage(b"\x11\x22"))
    m.ptr.ocp(0, 1)
    m.clock.now = m.clock.next_time
    m.clock.run_due()
    assert m.ptr.ready
    m.ptr.ocp(1, 1)                          # stop with a frame in the buffer
    m.ptr.ocp(0, 1)
    assert m.ptr.ina(0, 1) == 0x11
    assert not m.ptr.ready


def punch_program(n):
    return [OCP | 0o002, 0o140040, STA | 0,
            LDA | IDX | 0o300, OTA | 0o002, JMP | CUR | 0o004,
            IRS | 0, IRS | 0o200, JMP | CUR | 0o003, HLT]


def test_punch_warms_up_then_punches_110_frames_per_second(tmp_path):
    m = Machine("ddp116")
    m.ptp.attach_file(tmp_path / "out.ptp")
    m.deposit(0o1000, punch_program(11))
    m.deposit(0o300, list(range(0o200, 0o213)))
    m.deposit(0o200, [(-11) & 0xFFFF])
    m.cpu.p = 0o1000
    assert m.cpu.run(10**11) == "HLT"
    m.ptp.flush()
    assert (tmp_path / "out.ptp").read_bytes() == bytes(range(0o200, 0o213))
    assert 5.0 + 10 / 110 <= m.seconds < 5.0 + 10 / 110 + 0.001


def test_a_full_punch_stops_accepting_and_says_so(tmp_path):
    m = Machine("ddp116")
    m.ptp.capacity = 5
    m.deposit(0o1000, punch_program(8))
    m.deposit(0o200, [(-8) & 0xFFFF])
    m.cpu.p = 0o1000
    assert m.cpu.run(m.cpu.cycles + m.clock.us(8e6)) == "limit"
    assert len(m.ptp.frames) == 5
    assert any("reel full" in w for w in m.bus.warnings)


def test_jmp_star_idles_to_the_next_event_exactly():
    def build(skip):
        m = Machine("ddp116", idle_skip=skip)
        m.deposit(0o63, [0o500])
        m.deposit(0o500, [0, HLT])
        m.deposit(0o1000, [0o004200, 0o170020, OCP | 0o104, 0o000401, JMP | CUR | 0o004])
        m.deposit(0o200, [0o000040])             # ASR mask bit
        m.cpu.p = 0o1000
        m.cpu.run(10**9)
        return m
    a, b = build(True), build(False)
    assert a.cpu.cycles == b.cpu.cycles
    assert a.memory[0o500] & 0o37777 == 0o1004


def test_rtc_ticks_60_times_a_second_on_the_316():
    m = Machine("h316")
    m.deposit(0o61, [(-60) & 0xFFFF])
    # OCP '20 start; SKS '20 (skip if not interrupting) JMP *+2 ; JMP *-1 ... wait for rollover
    m.deposit(0o1000, [OCP | 0o020, SKS | 0o020, JMP | CUR | 0o004, JMP | CUR | 0o001, HLT])
    m.cpu.p = 0o1000
    assert m.cpu.run(10**10) == "HLT"
    assert m.memory[0o61] == 0
    assert 0.999 < m.seconds < 1.001

"""Standard interrupt through '63, the ENB delay, the START button."""
import pytest

from emulator.io import Device
from emulator.machine import Machine

ENB, INH, HLT = 0o000401, 0o001001, 0
IRS = 0o024000


class Requester(Device):
    """Requests an interrupt (mask bit '000010) at a chosen time, until OCP'd."""
    name = "requester"
    mask_bit = 0o000010

    def __init__(self, at):
        self.at = at

    def attach(self, bus):
        super().attach(bus)
        self.clock.at(self.at, lambda: bus.irq(self.mask_bit, True))

    def ocp(self, fn, dev):
        self.bus.irq(self.mask_bit, False)

    def sks(self, fn, dev):
        return not self.bus.requests & self.mask_bit


def machine_with_handler(at):
    m = Machine("ddp116")
    m.bus.attach(Requester(at), 0o30)
    # '63 -> '500 (entry word); handler at '501: count in '600, clear device, HLT
    m.deposit(0o63, [0o500])
    m.deposit(0o500, [0, IRS | 0o600, 0o030030, HLT])
    return m


def test_interrupt_is_a_jst_through_63_costing_three_cycles():
    m = machine_with_handler(at=100)
    # program: SMK with the device's bit, ENB, then count forever
    m.deposit(0o1000, [0o004200, 0o170020, ENB] + [IRS | 0o601] * 200)
    m.deposit(0o200, [0o000010])
    m.cpu.p = 0o1000
    assert m.cpu.run(10_000) == "HLT"
    ret = m.memory[0o500] & 0o37777
    assert m.memory[0o600] == 1
    # the instruction interrupted was the one starting at or after time 100
    executed = m.memory[0o601]
    assert ret == 0o1003 + executed
    t_int = 4 + 4 + 2 + 6 * executed          # LDA, SMK, ENB, IRS x n
    assert t_int >= 100 and t_int - 6 < 100
    # entry 6 + IRS 6 + OCP 4 + HLT 3
    assert m.cpu.cycles == t_int + 6 + 6 + 4 + 3
    assert not m.cpu.pi


def test_masked_request_is_not_taken():
    m = machine_with_handler(at=10)
    m.deposit(0o1000, [ENB] + [IRS | 0o601] * 20 + [HLT])
    m.cpu.p = 0o1000
    assert m.cpu.run(10_000) == "HLT"
    assert m.memory[0o600] == 0 and m.memory[0o601] == 20


def test_enb_takes_effect_after_the_next_instruction():
    m = machine_with_handler(at=0)
    m.deposit(0o200, [0o000010])
    # request already pending: ENB; IRS '601; ... the IRS must still run first
    m.deposit(0o1000, [0o004200, 0o170020, ENB, IRS | 0o601, IRS | 0o602, HLT])
    m.cpu.p = 0o1000
    m.cpu.run(10_000)
    assert m.memory[0o601] == 1 and m.memory[0o602] == 0
    assert m.memory[0o500] & 0o37777 == 0o1004


def test_inh_right_after_enb_cancels_it():
    m = machine_with_handler(at=0)
    m.deposit(0o200, [0o000010])
    m.deposit(0o1000, [0o004200, 0o170020, ENB, INH, IRS | 0o601, HLT])
    m.cpu.p = 0o1000
    m.cpu.run(10_000)
    assert m.memory[0o600] == 0 and m.memory[0o601] == 1


def test_enb_then_jmp_indirect_returns_before_a_new_interrupt():
    m = machine_with_handler(at=0)
    # handler re-enables and returns without clearing the device: the JMP* must
    # complete first, then the interrupt comes again at the return address
    m.deposit(0o500, [0, IRS | 0o600, ENB, 0o102500])
    m.deposit(0o200, [0o000010])
    m.deposit(0o1000, [0o004200, 0o170020, ENB, IRS | 0o601, IRS | 0o601, HLT])
    m.cpu.p = 0o1000
    m.cpu.run(2_000)
    # ENB's delay lets the first IRS run, then every return lands on '1004
    # and the still-pending request re-enters before '1004 executes
    assert m.memory[0o601] == 1
    assert m.memory[0o600] > 10
    assert m.memory[0o500] & 0o37777 == 0o1004


def test_start_button_interrupt_needs_no_mask_bit():
    m = Machine("ddp116")
    m.deposit(0o63, [0o500])
    m.deposit(0o500, [0, HLT])
    m.deposit(0o1000, [ENB, 0o003001])       # ENB; JMP *
    m.clock.at(1000, m.cpu.press_start)
    m.cpu.p = 0o1000
    assert m.cpu.run(100_000) == "HLT"
    assert m.memory[0o500] & 0o37777 == 0o1001
    # pressed at 1000, released 1000 later: the interrupt is taken at release
    assert 2000 <= m.cpu.cycles - 6 - 3 <= 2002


def test_start_pressed_during_a_hlt_continues():
    m = Machine("ddp116")
    m.deposit(0o1000, [HLT, IRS | 0o600, HLT])
    m.cpu.p = 0o1000
    m.clock.at(0, m.cpu.press_start)
    assert m.cpu.run(100_000) == "HLT"
    assert m.memory[0o600] == 1 and m.cpu.p == 0o1003


@pytest.mark.parametrize("clear, interrupted", [(False, True), (True, False)])
def test_master_clear_forgets_a_latched_start_request(clear, interrupted):
    # START pressed and released while a program runs with interrupts off: the
    # request is latched; a master clear drops it, so a later ENB is not interrupted
    m = Machine("ddp116")
    m.deposit(0o1000, [0o003000])            # JMP *
    m.clock.at(100, m.cpu.press_start)
    m.cpu.p = 0o1000
    m.cpu.run(5_000)
    if clear:
        m.master_clear()
    m.deposit(0o63, [0o500])
    m.deposit(0o500, [0, HLT])
    m.deposit(0o1000, [ENB, 0o003001, HLT])  # ENB; JMP *
    m.cpu.p = 0o1000
    m.cpu.run(m.cpu.cycles + 10_000)
    assert (m.memory[0o500] != 0) == interrupted
    assert m.cpu.stop_reason == ("HLT" if interrupted else "limit")

"""The I/O bus: devices plug in by device address and raise interrupt requests.

A device implements the four I/O instructions for the function codes it knows.
``ina`` returns the word to OR into A, or ``None`` when not ready (no skip);
``ota`` returns True when the word was taken (skip).  A device raises or drops its
standard-interrupt request with ``bus.irq(mask_bit, on)``; the request is honoured
when the SMK mask has that bit set (the Series 16 standard interrupt through '63).
"""
from __future__ import annotations

from .clock import Event


class Device:
    """Base class: a device with no function codes does nothing and never skips."""

    name = "device"
    addresses: tuple[int, ...] = ()
    mask_bit = 0  # SMK bit ('100000 .. '000001) of this device's interrupt

    _timer = None       # this device's one Event, reused by every start of its timer

    def attach(self, bus: "Bus") -> None:
        self.bus = bus
        self.clock = bus.clock

    def reset(self) -> None:  # master clear
        self.stop_timer()
        if self.mask_bit:
            self.bus.irq(self.mask_bit, False)

    # --- one pending event per device: all most devices need --------------------------
    def start_timer(self, delay: int, callback, name: str = "") -> None:
        """Call ``callback`` ``delay`` half-cycles from now (replacing a pending one)."""
        ev = self._timer
        if ev is None:
            ev = self._timer = Event(0, 0, callback, name or self.name)
            ev.alive = False
        elif ev.alive:
            self.clock.cancel(ev)
        ev.callback = callback
        ev.name = name or self.name
        self.clock.schedule(ev, self.clock.now + delay)

    def stop_timer(self) -> None:
        ev = self._timer
        if ev is not None and ev.alive:
            self.clock.cancel(ev)

    @property
    def timer_running(self) -> bool:
        return self._timer is not None and self._timer.alive

    def ocp(self, fn: int, dev: int) -> None:
        self.bus.unknown(self, "OCP", fn, dev)

    def sks(self, fn: int, dev: int) -> bool:
        self.bus.unknown(self, "SKS", fn, dev)
        return False

    def ina(self, fn: int, dev: int):
        self.bus.unknown(self, "INA", fn, dev)
        return None

    def ota(self, fn: int, dev: int, a: int) -> bool:
        self.bus.unknown(self, "OTA", fn, dev)
        return False

    def status(self) -> str:
        return ""


class Bus:
    def __init__(self, clock):
        self.clock = clock
        self.devices: dict[int, Device] = {}
        self.devtab: list[Device] = [NoDevice()] * 64   # indexed by the CPU's I/O handlers
        self.requests = 0        # OR of mask bits of devices requesting an interrupt
        self.on_irq = lambda: None   # the CPU's wake-up when a request appears
        self.warnings: list[str] = []
        self.cpu = None

    def attach(self, device: Device, *addresses: int) -> Device:
        device.attach(self)
        for a in addresses or device.addresses:
            self.devices[a & 0o77] = device
            self.devtab[a & 0o77] = device
        return device

    def device(self, address: int) -> Device | None:
        return self.devices.get(address & 0o77)

    def all_devices(self):
        seen = []
        for d in self.devices.values():
            if d not in seen:
                seen.append(d)
        return seen

    def irq(self, mask_bit: int, on: bool) -> None:
        if on:
            if not self.requests & mask_bit:
                self.requests |= mask_bit
                self.on_irq()
        else:
            self.requests &= ~mask_bit

    def unknown(self, device, op, fn, dev):
        msg = f"{op} '{fn:02o}{dev:02o}: function not implemented by {device.name}"
        if len(self.warnings) < 100:
            self.warnings.append(msg)

    def reset(self):
        self.requests = 0
        for d in self.all_devices():
            d.reset()


class NoDevice(Device):
    """What answers at an unassigned address: nothing, no skip."""
    name = "no device"

    def ocp(self, fn, dev):
        pass

    def sks(self, fn, dev):
        return False

    def ina(self, fn, dev):
        return None

    def ota(self, fn, dev, a):
        return False

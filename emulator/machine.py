"""A whole Series 16 machine: clock, memory, CPU, I/O bus and the standard devices."""
from __future__ import annotations

from . import isa
from .clock import Clock
from .cpu import CPU, CPUConfig
from .io import Bus

# The key-in loader ('1-'17), high-speed reader and ASR versions (note section 16.1).
KEYIN_PTR = (0o010057, 0o030001, 0o131001, 0o002003, 0o101040, 0o002003, 0o010000,
             0o131001, 0o002010, 0o041470, 0o130001, 0o002013, 0o110000, 0o024000,
             0o100040)
KEYIN_ASR = tuple(w ^ 0o5 if w in (0o030001, 0o131001, 0o130001) else w
                  for w in KEYIN_PTR)


class Machine:
    """Builds a machine of one model.  Devices plug into ``bus`` by address."""

    def __init__(self, model: str = "ddp116", memory_words: int | None = None,
                 illegal: str = "stop", idle_skip: bool = True,
                 protect_keyin: bool | None = None, devices: bool = True,
                 blocks: bool = True):
        if model not in isa.MODELS:
            raise ValueError(f"unknown machine {model!r}; choose from {', '.join(isa.MODELS)}")
        self.model = isa.MODELS[model]
        words = self.model.memory_words if memory_words is None else memory_words
        if words not in isa.MEMORY_SIZES:
            raise ValueError(f"memory must be one of {', '.join(map(str, isa.MEMORY_SIZES))} words")
        self.clock = Clock(self.model.cycle_us)
        self.bus = Bus(self.clock)
        self.memory = [0] * words
        self.cpu = CPU(CPUConfig(self.model, illegal, idle_skip, protect_keyin, blocks),
                       self.memory, self.bus, self.clock)
        if devices:
            self._standard_devices()
        self.keyin_loader("ptr")     # toggled in once; '1-'17 keep it (protected on 316/516)

    def _standard_devices(self):
        from .devices.asr33 import ASR33
        from .devices.ptr import PaperTapeReader
        from .devices.ptp import PaperTapePunch
        from .devices.lpt import LinePrinter
        self.asr = self.bus.attach(ASR33(), 0o04)
        self.ptr = self.bus.attach(PaperTapeReader(), 0o01)
        self.ptp = self.bus.attach(PaperTapePunch(), 0o02)
        self.lpt = self.bus.attach(LinePrinter(), 0o03)
        if self.model.has_rtc:
            from .devices.rtc import RealTimeClock
            self.rtc = self.bus.attach(RealTimeClock(self.cpu), 0o20)

    # --- front panel -------------------------------------------------------------------
    def deposit(self, address: int, words) -> None:
        """Memory access from the console: no write protection."""
        for i, w in enumerate(words):
            self.memory[(address + i) % len(self.memory)] = w & 0xFFFF

    def examine(self, address: int, count: int = 1) -> list[int]:
        return [self.memory[(address + i) % len(self.memory)] for i in range(count)]

    def keyin_loader(self, device: str = "ptr") -> None:
        self.deposit(1, KEYIN_PTR if device == "ptr" else KEYIN_ASR)

    def master_clear(self) -> None:
        self.cpu.master_clear()

    def start(self, address: int | None = None, limit: int | None = None, **kw) -> str:
        if address is not None:
            self.cpu.p = address
        return self.cpu.run(limit, **kw)

    def run_for(self, half_cycles: int, **kw) -> str:
        return self.cpu.run(self.cpu.cycles + half_cycles, **kw)

    @property
    def seconds(self) -> float:
        return self.clock.seconds(self.cpu.cycles)

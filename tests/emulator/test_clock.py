"""The event queue: time order, scheduling order at one time, cancelling, and a
device's one reused timer Event (its cancelled starts left in the queue never run)."""
from emulator.clock import NEVER, Clock
from emulator.io import Bus, Device


def run_to(clock, t):
    clock.now = t
    clock.run_due()


def test_events_run_in_time_order_then_in_scheduling_order():
    c = Clock()
    ran = []
    for t, name in ((30, "c"), (10, "a"), (30, "d"), (10, "b"), (20, "x")):
        c.at(t, lambda n=name: ran.append((c.now, n)), name)
    run_to(c, 30)
    assert ran == [(10, "a"), (10, "b"), (20, "x"), (30, "c"), (30, "d")]
    assert c.now == 30 and c.next_time == NEVER and not c.pending()


def test_cancelled_event_never_runs_and_the_earliest_tells_the_cpu():
    c = Clock()
    woken, unwoken, ran = [], [], []
    c.wake, c.unwake = woken.append, unwoken.append
    e1 = c.at(10, lambda: ran.append(1))
    c.at(20, lambda: ran.append(2))
    e3 = c.at(30, lambda: ran.append(3))
    assert woken == [10]                 # only an event earlier than every other
    c.cancel(e3)                         # not the earliest: the CPU stops as before
    assert unwoken == [] and c.next_time == 10
    c.cancel(e1)
    assert unwoken == [10] and c.next_time == 20
    c.cancel(e1)                         # twice: nothing more
    assert unwoken == [10]
    run_to(c, 100)
    assert ran == [2]
    c.cancel(e1)                         # run or cancelled: cancelling does nothing
    assert c.next_time == NEVER


class Ticker(Device):
    name = "ticker"

    def __init__(self):
        self.fired = []

    def fire(self):
        self.fired.append(self.clock.now)


def test_a_restarted_device_timer_runs_once_at_its_last_start():
    c = Clock()
    dev = Bus(c).attach(Ticker(), 0o30)
    other = []
    c.at(5, lambda: other.append(c.now))
    dev.start_timer(50, dev.fire)        # queued behind the event at 5
    c.now = 2
    dev.start_timer(20, dev.fire)        # replaces it: its entry stays queued, dead
    assert dev.timer_running and c.next_time == 5
    assert [e.name for e in c.pending()] == ["", "ticker"]
    run_to(c, 100)
    assert other == [5] and dev.fired == [22] and not dev.timer_running
    dev.start_timer(7, dev.fire, "again")    # the same Event, rescheduled
    run_to(c, 200)
    assert dev.fired == [22, 107]
    dev.start_timer(3, dev.fire)
    dev.stop_timer()
    run_to(c, 300)
    assert dev.fired == [22, 107] and c.next_time == NEVER


def test_a_device_timer_keeps_its_place_among_events_due_at_the_same_time():
    c = Clock()
    dev = Bus(c).attach(Ticker(), 0o30)
    ran = []
    dev.fire = lambda: ran.append("dev")
    c.at(10, lambda: ran.append("first"))
    dev.start_timer(10, dev.fire)
    c.at(10, lambda: ran.append("last"))
    run_to(c, 10)
    assert ran == ["first", "dev", "last"]

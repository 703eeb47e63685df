"""`ddp116 profile` charges every cycle of a run to a subroutine."""
from tools.boot import ROOT
from tools.cli import main

DEMO = str(ROOT / "dap_src" / "demo" / "hello.dap")


def test_profile_of_the_demo(tmp_path):
    out = tmp_path / "p.txt"
    assert main(["profile", DEMO, "--keys", "ab", "--output", str(out)]) == 0
    rows = {line.split()[0]: line.split() for line in out.read_text().splitlines()[1:]}
    assert set(rows) >= {"OUT", "IN", "CRLF", "TYPE", "total"}
    # CRLF: at the start and before the first prompt (after a RETURN, which the
    # ASR prints itself, the demo types only the line feed)
    assert int(rows["CRLF"][1]) == 2
    assert int(rows["TYPE"][1]) == 1
    # the teletype routines take almost all the time: they wait for the printer/keys
    cyc = {name: float(r[-3]) for name, r in rows.items()}     # the cycles column
    total = cyc.pop("total")
    assert cyc["OUT"] + cyc["IN"] > 0.99 * total
    cycles = sum(cyc.values())
    assert abs(cycles - total) < 1e-6

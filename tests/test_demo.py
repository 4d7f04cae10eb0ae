"""`make demo` stamps every result file it wrote with its envelope, and leaves older ones alone."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

from tpsim import demo
from tpsim.format import provenance


def test_the_demo_stamps_what_it_wrote(tmp_path: Path, monkeypatch) -> None:
    out, sweep = tmp_path / "demo", tmp_path / "sweeps" / "demo"
    out.mkdir(parents=True)
    stale = out / "old_o4p6.md"
    stale.write_text("# from an earlier demo\n")
    os.utime(stale, (time.time() - 3600,) * 2)

    def evaluations() -> bool:
        (out / "cv_test_o4p6.json").write_text(json.dumps({"wsade": 1.2}))
        (out / "cv_test_o4p6.md").write_text("# cv\n")
        return True

    def sweep_step() -> None:
        (sweep / "plots").mkdir(parents=True)
        (sweep / "cells" / "c").mkdir(parents=True)
        (sweep / "cells" / "c" / "cell.json").write_text("{}")
        (sweep / "report.md").write_text("# Sweep\n")
        (sweep / "details.json").write_text("[]")
        (sweep / "plots" / "a.png").write_bytes(b"png")

    monkeypatch.setattr(demo, "OUT", out)
    monkeypatch.setattr(demo, "SWEEP_OUT", sweep)
    monkeypatch.setattr(demo, "real_data_step", evaluations)
    monkeypatch.setattr(demo, "synthetic_step", lambda: None)
    monkeypatch.setattr(demo, "sweep_step", sweep_step)
    assert demo.main() == 0
    for path in (out / "cv_test_o4p6.json", out / "cv_test_o4p6.md", sweep / "report.md"):
        assert provenance.read_envelope(path)["command"] == "make demo"
    assert provenance.read_envelope(stale) is None
    assert (
        provenance.covering_envelope(sweep / "plots" / "a.png", tmp_path)["command"] == "make demo"
    )
    assert provenance.covering_envelope(sweep / "details.json", tmp_path) is not None
    assert (
        provenance.read_envelope(sweep / "cells" / "c" / "cell.json") is None
    )  # the cache is not a result

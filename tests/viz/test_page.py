"""The inspect page in a real headless browser (Chromium): it renders, and a header click sorts."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from tpsim.viz.page import cases_page

ROWS = [
    {"file": "a.txt", "frame": 0, "agent": 5, "class": "vehicle", "ade": 1.5, "nn": 3.0},
    {
        "file": "b.txt",
        "frame": 6,
        "agent": 2,
        "class": "pedestrian",
        "ade": 12.25,
        "nn": float("nan"),
    },
    {"file": "c.txt", "frame": 12, "agent": 9, "class": "bicycle", "ade": 3.0, "nn": 1.0},
]
COLUMNS = ["file", "frame", "agent", "class", "ade", "nn"]
# Clicks the header named by its text (twice for descending), then writes the agent column's order
# into the page so that --dump-dom shows it.
_PROBE = """<script>
function clickHeader(name) { Array.prototype.slice.call(document.querySelectorAll('th'))
  .filter(function (h) { return h.textContent === name; })[0].click(); }
function agents() { return Array.prototype.slice.call(document.querySelectorAll('tbody tr'))
  .map(function (r) { return r.cells[3].textContent; }).join(','); }
var log = ['before=' + agents()];
clickHeader('ade'); log.push('ade_up=' + agents());
clickHeader('ade'); log.push('ade_down=' + agents());
clickHeader('class'); log.push('class_up=' + agents());
clickHeader('nn'); log.push('nn_up=' + agents());
var p = document.createElement('pre'); p.id = 'probe'; p.textContent = log.join(';');
document.body.appendChild(p);
</script></body>"""


def _browser() -> str | None:
    return next(
        (b for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)), None
    )


def _chromium(browser: str, *args: str) -> subprocess.CompletedProcess[str]:
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=60, check=False)


def test_page_sorts_in_a_real_browser(tmp_path: Path) -> None:
    browser = _browser()
    if browser is None:
        pytest.skip(
            "no headless browser installed (apt-get install chromium) - the page's sorting is "
            "untested here"
        )
    page = cases_page("cases", ["a note"], COLUMNS, ROWS, [None, None, None])
    index = tmp_path / "index.html"
    index.write_text(page)
    shot = tmp_path / "shot.png"
    res = _chromium(browser, f"--screenshot={shot}", "--window-size=900,600", index.as_uri())
    assert shot.is_file() and shot.stat().st_size > 5_000, res.stderr[-500:]
    probe = tmp_path / "probe.html"
    probe.write_text(page.replace("</body>", _PROBE))
    res = _chromium(browser, "--dump-dom", "--virtual-time-budget=3000", probe.as_uri())
    m = re.search(r'<pre id="probe">([^<]*)</pre>', res.stdout)
    assert m, f"no probe output from {browser}: {res.stderr[-500:]}"
    log = dict(item.split("=") for item in m.group(1).split(";"))
    assert log["before"] == "5,2,9"
    assert log["ade_up"] == "5,9,2"  # numeric: 1.5 < 3 < 12.25 (a text sort would put 12.25 second)
    assert log["ade_down"] == "2,9,5"
    assert log["class_up"] == "9,2,5"  # bicycle, pedestrian, vehicle
    assert log["nn_up"] == "9,5,2"  # the empty (NaN) cell last

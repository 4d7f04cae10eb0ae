"""The term registry: the built-in terms as declared, and the how-to followed once
(docs/howto/add-observation-term.md): a toy term written as the page says, into a copy of the
package, is one module and one registry line that TOML, the offline model and the online
observer all take."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
from dataclasses import fields
from pathlib import Path

import numpy as np

from tpsim.observation import ClassNoise, observation_from_spec, observe_with_truth
from tpsim.observation.registry import PINNED_DRAWS, TERMS, draw_order, params

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "howto" / "add-observation-term.md"
REGISTRY_LINE = '"cross_jitter": CrossJitter(),'
IMPORT_LINE = "from tpsim.observation.terms.cross_jitter import CrossJitter"


def test_class_noise_is_made_of_the_terms_parameters() -> None:
    assert [f.name for f in fields(ClassNoise)] == [p.name for p in params()]
    assert list(TERMS) == [
        "position",
        "time_jitter",
        "outliers",
        "heading",
        "size",
        "misses",
        "fragments",
    ]
    # the built-in terms draw in the order shipped files were made with
    assert tuple(n for n, _ in draw_order()) == PINNED_DRAWS
    base = observation_from_spec("apollo").vehicle
    twice = base.scaled(2.0)  # the level as apollo*2 applies it
    assert twice.rho == base.rho and twice.sigma_along == 2 * base.sigma_along  # shape, amplitude
    assert twice.miss_rate == 2 * base.miss_rate and base.scaled(1e3).miss_rate == 1.0  # a rate
    assert ClassNoise().is_zero and ClassNoise(rho=0.5).is_zero and not base.is_zero


def _tracks():  # two cars driving along +x at 10 m/s (heading 0: across the heading is +y)
    from tpsim.format import Tracks

    f = np.repeat(np.arange(40), 2)
    i = np.tile([1, 2], 40)
    return Tracks.from_columns(
        frame=f,
        object_id=i,
        object_type=np.ones(len(f), dtype=np.int64),
        x=5.0 * f,
        y=20.0 * i,
        z=np.zeros(len(f)),
        length=np.full(len(f), 4.0),
        width=np.full(len(f), 2.0),
        height=np.full(len(f), 1.5),
        heading=np.zeros(len(f)),
    )


_SCRIPT = """
import json, sys
import numpy as np
from tests.observation.test_terms import _tracks
from tpsim.observation import load_config, observation_from_spec, observe_with_truth
from tpsim.observation.online import OnlineObserver

t = _tracks()
apollo = observe_with_truth(t, observation_from_spec("apollo"), 7).tracks
toy = observe_with_truth(t, load_config(sys.argv[1]), 7)
ob = OnlineObserver(load_config(sys.argv[1]), seed=3)
s = t.frame == 0
p = ob.observe([1, 2], t.object_type[s], np.c_[t.x[s], t.y[s]], t.heading[s], t.length[s],
               t.width[s], np.zeros((2, 2)))
print(json.dumps({
    "apollo": [apollo.x.tolist(), apollo.y.tolist(), apollo.object_id.tolist()],
    "x": (toy.tracks.x - toy.truth.x).tolist(),
    "y": (toy.tracks.y - toy.truth.y).tolist(),
    "keys": [[int(i), int(f)] for i, f in zip(toy.truth.object_id, toy.truth.frame)],
    "online": (p.xy - np.c_[t.x[s], t.y[s]]).tolist(),
}))
"""


def test_the_howto_adds_a_term_with_one_module_and_one_registry_line(tmp_path: Path) -> None:
    text = PAGE.read_text(encoding="utf-8")
    module = textwrap.dedent(re.findall(r"```python\n(.*?)```", text, flags=re.S)[0])
    assert REGISTRY_LINE in text and IMPORT_LINE in text
    # follow the page in a copy of the package: the module, the import and the registry line
    pkg = tmp_path / "tpsim"
    shutil.copytree(ROOT / "tpsim", pkg, ignore=shutil.ignore_patterns("__pycache__"))
    (pkg / "observation" / "terms" / "cross_jitter.py").write_text(module, encoding="utf-8")
    registry = pkg / "observation" / "registry.py"
    src = registry.read_text(encoding="utf-8")
    src = src.replace("\nTERMS: dict", f"{IMPORT_LINE}\n\nTERMS: dict", 1)
    src = src.replace("\n}\n", f"\n    {REGISTRY_LINE}\n}}\n", 1)
    registry.write_text(src, encoding="utf-8")
    toml = tmp_path / "toy.toml"
    toml.write_text("[vehicle]\nacross_jitter = 0.5\n", encoding="utf-8")
    (tmp_path / "tests" / "observation").mkdir(parents=True)
    for init in ("tests/__init__.py", "tests/observation/__init__.py"):
        shutil.copy(ROOT / init, tmp_path / init)
    shutil.copy(Path(__file__), tmp_path / "tests" / "observation" / "test_terms.py")
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    run = subprocess.run(
        [sys.executable, "-c", _SCRIPT, str(toml)],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    # the other terms keep their draws: apollo gives the same tracks as without the toy
    before = observe_with_truth(_tracks(), observation_from_spec("apollo"), 7).tracks
    assert out["apollo"] == [before.x.tolist(), before.y.tolist(), before.object_id.tolist()]
    # the toy alone: no error along the heading (x), 0.5 x its own normals across it (y), which
    # are the generator's 12th block of draws after the 7 normals and 4 uniforms of the others
    m = len(_tracks())
    rng = np.random.default_rng(7)
    for _ in range(7):
        rng.standard_normal(m)
    for _ in range(4):
        rng.random(m)
    w = rng.standard_normal(m)  # in track order: object 1's frames, then object 2's
    track_pos = {(i, f): k for k, (i, f) in enumerate((i, f) for i in (1, 2) for f in range(40))}
    want = [0.5 * w[track_pos[(i, f)]] for i, f in out["keys"]]
    assert np.allclose(out["x"], 0.0, atol=1e-12)
    assert np.allclose(out["y"], want, rtol=0, atol=1e-12)
    assert np.std(out["y"]) > 0.2
    # the online observer runs it too: a displacement across the heading only
    online = np.array(out["online"])
    assert np.allclose(online[:, 0], 0.0, atol=1e-12) and np.all(np.abs(online[:, 1]) > 0)

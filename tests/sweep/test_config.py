from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.errors import TpsimError
from tpsim.sweep.config import default_config, load_sweep, resolve_sweep


def test_defaults_and_seed_count() -> None:
    s = resolve_sweep({"seeds": 3, "densities": "0.5, 1,2"})
    assert s.models == ("cv",) and s.scenarios == ("crossroad",)
    assert s.seeds == (0, 1, 2)
    assert s.densities_of("crossroad") == (0.5, 1.0, 2.0) == s.shared_densities
    assert (s.obs, s.pred, s.executor, s.workers) == (4, 6, "local", 2)
    assert s.out == "results/sweeps/sweep"


def test_name_follows_out_folder() -> None:
    s = resolve_sweep({"out": "/tmp/x/my-sweep"})
    assert s.name == "my-sweep" and s.out == "/tmp/x/my-sweep"


def test_resolved_toml_round_trips(tmp_path: Path) -> None:
    s = resolve_sweep(
        {
            "models": ["cv", "kalman"],
            "scenarios": ["crossroad", "hw-intersection"],
            "densities": [0.5, 4],
            "observation": ["none", "apollo*2"],
            "pedestrians": [0, 2.5],
            "bicycles": 3,
            "seeds": [1, 5],
            "duration": 90,
            "executor": "ray",
            "ray_address": "auto",
            "out": str(tmp_path / "o"),
        }
    )
    p = tmp_path / "sweep.toml"
    p.write_text(s.to_toml())
    assert resolve_sweep(load_sweep(p), str(p)) == s


def test_unknown_key_is_named(tmp_path: Path) -> None:
    p = tmp_path / "s.toml"
    p.write_text('models = ["cv"]\ndensity = [1, 2]\n')
    with pytest.raises(TpsimError, match=r"s\.toml: density: unknown key"):
        resolve_sweep(load_sweep(p), str(p))


def test_malformed_toml_names_file_and_line(tmp_path: Path) -> None:
    p = tmp_path / "bad.toml"
    p.write_text('models = ["cv"]\ndensities = 0.5, 1\nseeds = 2\n')
    with pytest.raises(TpsimError, match=r"bad\.toml: invalid TOML: .*line"):
        load_sweep(p)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("densities", [1, -2], r"densities\[1\]: must be in \(0, 100\]"),
        ("densities", "1,x", "densities: '1,x' is not a comma-separated list of numbers"),
        ("seeds", 0, r"seeds: must be in \[1, 1000\], not 0"),
        ("models", [], "models: must be a non-empty list"),
        ("executor", "dask", "executor: must be one of local, ray, not 'dask'"),
        ("workers", 0, r"workers: must be in \[1, 1024\]"),
        ("duration", -5, r"duration: must be in \(0, 86400\]"),
        ("real_split", "val", "real_split: must be one of train, test, all"),
        ("pedestrians", [-1], r"pedestrians\[0\]: must be in \[0, 100\]"),
        ("bicycles", "1,1", "bicycles: must not repeat a value"),
        ("observation", [""], "observation: an empty name"),
        ("observation", ["fog"], "observation: .*fog"),
        ("observation", ["apollo*x"], "observation: .*level"),
    ],
)
def test_bad_values(key: str, value: object, message: str) -> None:
    with pytest.raises(TpsimError, match=message):
        resolve_sweep({key: value})


def test_densities_per_scenario(tmp_path: Path) -> None:
    user = {
        "scenarios": ["crossroad", "hw-intersection"],
        "densities": {"crossroad": [0.5, 1], "hw-intersection": "0.25,0.5"},
    }
    s = resolve_sweep(user)
    assert s.densities_of("crossroad") == (0.5, 1.0) and s.densities_of("hw-intersection") == (
        0.25,
        0.5,
    )
    assert s.shared_densities is None
    p = tmp_path / "sweep.toml"
    p.write_text(s.to_toml())
    assert resolve_sweep(load_sweep(p), str(p)) == s
    with pytest.raises(TpsimError, match="densities: no entry for scenario 'hw-intersection'"):
        resolve_sweep({**user, "densities": {"crossroad": [1]}})
    with pytest.raises(TpsimError, match="densities.arterial: not one of the scenarios"):
        resolve_sweep({**user, "densities": {**user["densities"], "arterial": [1]}})
    with pytest.raises(TpsimError, match=r"densities.crossroad\[0\]: must be in \(0, 100\]"):
        resolve_sweep({**user, "densities": {**user["densities"], "crossroad": [0]}})


def test_new_axes_default_and_parse() -> None:
    s = resolve_sweep({})
    assert (s.observation, s.pedestrians, s.bicycles) == (("none",), (1.0,), (1.0,))
    s = resolve_sweep(
        {"observation": "none, apollo,apollo*2", "pedestrians": "0.5,2", "bicycles": 0}
    )
    assert s.observation == ("none", "apollo", "apollo*2")
    assert s.pedestrians == (0.5, 2.0) and s.bicycles == (0.0,)


def test_every_default_key_is_accepted() -> None:
    resolve_sweep({k: v for k, v in default_config().items() if v is not None})


def test_committed_sweep_files_resolve() -> None:
    root = Path(__file__).resolve().parents[2] / "sweeps"
    files = sorted(root.glob("*.toml"))
    assert {p.name for p in files} >= {"density.toml", "demo.toml"}
    for p in files:
        resolve_sweep(load_sweep(p), str(p))


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        (
            "densities",
            "0.5,,1",
            "densities: '0.5,,1' is not a comma-separated list of numbers (an empty item)",
        ),
        ("pedestrians", "1,,", "an empty item"),
        ("observation", "none,,apollo", "an empty item"),
        ("seeds", 10**9, "seeds: must be in [1, 1000], not 1000000000"),  # was list(range(1e9))
        ("seeds", [0, 2**40], "seeds[1]: must be in [0, 2147483647]"),
        ("obs", 5000, "obs: must be in [1, 1000]"),  # the checkpoint header's bound
        (
            "densities",
            {"crossroad": "0.5,,1"},
            "densities.crossroad: '0.5,,1' is not a comma-separated list",
        ),
    ],
)
def test_axes_are_strict_and_counts_bounded(key: str, value: object, message: str) -> None:
    """Issue 23, 19: '0.5,,1' was read as 0.5,1; every count and number has the range of its
    knob."""
    import re

    with pytest.raises(TpsimError, match=re.escape(message)):
        resolve_sweep({key: value})


def test_a_bad_value_in_a_sweep_file_names_its_line(tmp_path: Path) -> None:
    from tpsim.sweep.run import sweep_from_args

    p = tmp_path / "s.toml"
    p.write_text('models = ["cv"]\n\n[densities]\ncrossroad = [0.5, 1e6]\n')
    with pytest.raises(
        TpsimError, match=r"s\.toml:4: densities\.crossroad\[1\]: must be in \(0, 100\]"
    ):
        sweep_from_args(p, {})

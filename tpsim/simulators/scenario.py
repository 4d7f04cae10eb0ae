"""Scenario files (``scenarios/<name>.toml``) and the dispatcher behind ``tpsim generate``.

A scenario file is strict TOML: the keys common to every simulator (``simulator``, ``name``,
``seed``, ``duration``, ``density``: ``tpsim.simulators.base.CommonConfig``) and the backend's
own keys beside them. ``resolve_scenario`` decides every common value (flags over the file over
the backend's defaults), has the backend named by ``simulator`` build and check its part
(``tpsim.simulators.base.SIMULATORS``, imported only when needed, so importing this module has
no side effects and is cheap), and ``generate_scenario`` runs it and writes the output folder.
"""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.config import from_table, load_toml
from tpsim.errors import TpsimError
from tpsim.format.io import check_output_folder
from tpsim.observation import observation_from_spec, observation_from_table
from tpsim.resources import data_dir
from tpsim.simulators.base import (
    CLASS_DEMAND_RANGE,
    COMMON_KEYS,
    DENSITY_RANGE,
    DURATION_RANGE,
    SEED_RANGE,
    SIMULATORS,
    CommonConfig,
    Scenario,
    get_simulator,
    write_recording,
)
from tpsim.simulators.overlay import apply_overlay, load_overlay, refine_observation


def scenarios_dir() -> Path:
    """The shipped scenarios' folder (``scenarios/``, package data: ``tpsim.resources``)."""
    return data_dir("scenarios")


# ---------------------------------------------------------------------------- registry


def list_scenarios() -> list[str]:
    """Names of the scenario files in ``scenarios/`` (without ``.toml``), sorted."""
    return sorted(p.stem for p in scenarios_dir().glob("*.toml"))


def find_scenario(name_or_path: str | os.PathLike[str]) -> Path:
    """The file of a scenario given by name (``crossroad``) or by path (``my.toml``)."""
    text = str(name_or_path)
    path = Path(text)
    if text.endswith(".toml") or os.sep in text or "/" in text:
        if not path.is_file():
            raise TpsimError(f"{path}: no such scenario file")
        return path
    path = scenarios_dir() / f"{text}.toml"
    if not path.is_file():
        known = ", ".join(list_scenarios()) or "none"
        raise TpsimError(
            f"unknown scenario {text!r} (known: {known}; or give a path to a .toml file)"
        )
    return path


def load_scenario(name_or_path: str | os.PathLike[str]) -> tuple[str, str, dict[str, Any], Path]:
    """``(file stem, simulator, the file's table without 'simulator', file)`` of a scenario,
    unresolved."""
    path = find_scenario(name_or_path)
    table = load_toml(path)
    sim = table.pop("simulator", None)
    if sim is None:
        raise TpsimError(
            f"{path}: missing top-level key 'simulator' (one of: {', '.join(SIMULATORS)})"
        )
    if sim not in SIMULATORS:
        raise TpsimError(
            f"{path}: simulator: unknown simulator {sim!r} (one of: {', '.join(SIMULATORS)})"
        )
    return path.stem, sim, table, path


def _draw_seed() -> int:
    # A run without a seed still records the one it used, so it can be replayed.
    return int(np.random.SeedSequence().generate_state(1)[0]) % (int(SEED_RANGE.hi) + 1)


def resolve_scenario(
    name_or_path: str | os.PathLike[str] | None,
    *,
    duration: float | None = None,
    density: float | None = None,
    seed: int | None = None,
    net: str | os.PathLike[str] | None = None,
    pedestrians: float | None = None,
    bicycles: float | None = None,
    observation: str | None = None,
    behaviour: str | os.PathLike[str] | None = None,
) -> Scenario:
    """The scenario with every value decided: flags (when given) over the file over the backend.

    ``duration`` [s], ``density``, ``pedestrians``, ``bicycles`` (multipliers of the pedestrian and
    bicycle demand on top of density) and ``seed`` override the file's common keys; ``net`` runs a
    user's SUMO network: alone with random demand for every class the network permits, with a
    SUMO scenario in place of its network. A seed given nowhere is drawn once and recorded.
    ``observation`` (a spec: ``none``, ``apollo``, ``apollo*2``, ``obs.toml``) replaces the
    file's ``[observation]`` table (which is still checked); neither gives ``none``.
    ``behaviour`` (a shipped overlay's name, a path, or ``"none"``) replaces the file's
    ``behaviour`` overlay (``tpsim.simulators.overlay``; a path in the file is relative to the
    file).
    """
    for flag, value, rng in (
        ("--duration", duration, DURATION_RANGE),
        ("--density", density, DENSITY_RANGE),
        ("--seed", seed, SEED_RANGE),
        ("--pedestrians", pedestrians, CLASS_DEMAND_RANGE),
        ("--bicycles", bicycles, CLASS_DEMAND_RANGE),
    ):
        if value is not None:
            rng.check(value, flag)
    if name_or_path is None:
        if net is None:
            raise TpsimError(
                f"give --scenario NAME (known: {', '.join(list_scenarios())}) or --net FILE.net.xml"
            )
        net_path = Path(net)
        if not net_path.is_file():
            raise TpsimError(f"{net_path}: no such SUMO network file")
        name = net_path.name.split(".")[0] or "net"
        table: dict[str, Any] = {
            "simulator": "sumo",
            "network": str(net_path),
            "random_demand": True,
        }
        source = net_path
    else:
        name, simulator, table, source = load_scenario(name_or_path)
        table["simulator"] = simulator
        if net is not None:
            if simulator != "sumo":
                raise TpsimError(
                    f"{source}: --net works with SUMO scenarios only (this one is {simulator})"
                )
            table["network"] = str(net)
    overlay_path = _overlay_path(table, behaviour, Path(source))
    obs = observation_from_table(table.pop("observation", {}), str(source))
    if observation is not None:
        obs = observation_from_spec(observation)
    common_table = {k: table.pop(k) for k in COMMON_KEYS if k in table}
    common = from_table(CommonConfig, common_table, str(source))
    sim = get_simulator(common.simulator)
    chosen = next((s for s in (seed, common.seed, sim.default_seed) if s is not None), None)
    decided = replace(
        common,
        name=common.name or name,
        seed=_draw_seed() if chosen is None else int(chosen),
        duration=float(
            duration if duration is not None else common.duration or sim.default_duration
        ),
        density=float(density if density is not None else common.density),
        pedestrians=float(pedestrians if pedestrians is not None else common.pedestrians),
        bicycles=float(bicycles if bicycles is not None else common.bicycles),
    )
    config = sim.build(
        table, decided, str(source)
    )  # the scenario alone first: its own errors name it
    overlay = (
        None
        if overlay_path is None
        else load_overlay(overlay_path, decided.simulator, sim.behaviour_keys)
    )
    obs = refine_observation(obs, overlay)
    if overlay is not None:
        try:
            config = sim.build(apply_overlay(table, overlay), decided, str(source))
        except TpsimError as exc:  # the scenario alone was fine: the overlay's values are not
            raise overlay.error(exc, str(source)) from None
    return Scenario(
        common=decided,
        config=config,
        source=str(source),
        observation=obs,
        behaviour=str(overlay.path) if overlay else "",
        behaviour_sha256=overlay.sha256 if overlay else "",
    )


def behaviours_dir() -> Path:
    """The shipped behaviour overlays' folder (``scenarios/behaviour/``)."""
    return scenarios_dir() / "behaviour"


def find_behaviour(name_or_path: str | os.PathLike[str], base: Path | None = None) -> Path:
    """The overlay file of ``name_or_path``: a shipped overlay's name (``crossroad``:
    ``scenarios/behaviour/crossroad.toml``) or a ``.toml`` path (relative to ``base``, a folder, if
    given)."""
    text = str(name_or_path)
    if text.endswith(".toml") or os.sep in text or "/" in text:
        path = Path(text)
        return path if path.is_absolute() or base is None else base / path
    path = behaviours_dir() / f"{text}.toml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in behaviours_dir().glob("*.toml"))) or "none"
        raise TpsimError(
            f"unknown behaviour overlay {text!r} (shipped: {known}; or a path to a .toml file)"
        )
    return path


def _overlay_path(
    table: dict[str, Any], behaviour: str | os.PathLike[str] | None, source: Path
) -> Path | None:
    """Pop the file's ``behaviour`` key (a shipped overlay's name, or a path relative to the file);
    the overlay to lay over it: that one, or the ``behaviour`` given (``"none"``: no overlay)."""
    ref = table.pop("behaviour", None)
    if behaviour is not None:
        return None if str(behaviour) == "none" else find_behaviour(behaviour)
    if ref is None:
        return None
    if not isinstance(ref, str) or not ref:
        raise TpsimError(
            f"{source}: behaviour: expected a behaviour overlay's name or path, found {ref!r}"
        )
    try:
        return find_behaviour(ref, source.parent if source.suffix == ".toml" else None)
    except TpsimError as exc:
        raise TpsimError(f"{source}: behaviour: {exc}") from None


def generate_scenario(
    name_or_path: str | os.PathLike[str] | None,
    *,
    duration: float | None = None,
    density: float | None = None,
    seed: int | None = None,
    out: str | os.PathLike[str],
    overwrite: bool = False,
    progress: bool = True,
    net: str | os.PathLike[str] | None = None,
    pedestrians: float | None = None,
    bicycles: float | None = None,
    observation: str | None = None,
    ground_truth: bool = False,
    behaviour: str | os.PathLike[str] | None = None,
) -> Path:
    """Simulate a scenario (see ``resolve_scenario``) and write its output folder; returns ``out``.

    Writes ``<name>_<k>_frame.txt`` per simulated minute, ``metadata.json`` and the resolved
    ``scenario.toml`` atomically. ``out`` is checked first
    (``tpsim.format.io.check_output_folder``): an existing folder is replaced only with
    ``overwrite`` and only if tpsim wrote it. ``ground_truth`` also writes the exact tracks under
    ``ground_truth/`` (useful with an ``observation``: the noisy files beside the true ones).
    """
    out = check_output_folder(out, overwrite=overwrite, marker="metadata.json")  # before simulating
    scenario = resolve_scenario(
        name_or_path,
        duration=duration,
        density=density,
        seed=seed,
        net=net,
        pedestrians=pedestrians,
        bicycles=bicycles,
        observation=observation,
        behaviour=behaviour,
    )
    recording = get_simulator(scenario.simulator).run(scenario, progress=progress)
    return write_recording(out, scenario, recording, overwrite=overwrite, ground_truth=ground_truth)


def referenced_files(obj: Any, base: Path | None = None) -> list[Path]:
    """Every existing file named anywhere in ``obj`` (dataclasses, dicts, lists, tuples; ``Path``
    values and strings), relative names tried against ``base`` first; resolved, sorted, distinct.

    Generic on purpose: whatever file a backend's resolved config points at (a network, an
    additional or behaviour file) is found without the backend listing it.
    """
    import dataclasses

    found: set[Path] = set()

    def visit(v: Any) -> None:
        if dataclasses.is_dataclass(v) and not isinstance(v, type):
            for f in dataclasses.fields(v):
                visit(getattr(v, f.name))
        elif isinstance(v, dict):
            for x in v.values():
                visit(x)
        elif isinstance(v, list | tuple | set | frozenset):
            for x in v:
                visit(x)
        elif (
            isinstance(v, str | os.PathLike)
            and 0 < len(os.fspath(v)) < 4096
            and "\0" not in os.fspath(v)
        ):
            p = Path(v)
            for candidate in ([base / p] if base is not None and not p.is_absolute() else []) + [p]:
                try:
                    if candidate.is_file():
                        found.add(candidate.resolve())
                        break
                except OSError:  # a string that is no path (too long a component)
                    continue

    visit(obj)
    return sorted(found)


def scenario_files(name_or_path: str | os.PathLike[str], **flags: Any) -> list[Path]:
    """The files a run of the scenario reads: its TOML file and every file the resolved ``Scenario``
    names anywhere (its backend config, observation, overlays), found by ``referenced_files``.

    ``flags`` are ``resolve_scenario``'s keywords (a density or an observation may change what is
    read).
    """
    scenario = resolve_scenario(name_or_path, **flags)
    source = Path(scenario.source)
    return sorted({source.resolve(), *referenced_files(scenario, source.parent)})

"""Behaviour overlays: a TOML file of a simulator's behaviour keys laid over a scenario.

``tpsim calibrate --behaviour`` writes one (vehicle types, signal timing, walkers and riders for
SUMO; IDM and walker parameters for highway-env, plus the observation model they were fitted
with); ``tpsim generate --behaviour FILE``, or a scenario's own ``behaviour = "FILE"`` key (a path
relative to the scenario file), lays it over the scenario table before the backend builds it::

    # fitted by tpsim calibrate --behaviour ... (the command)
    simulator = "sumo"
    scenario = "crossroad"        # what it was fitted on (informative)
    [vtypes.car]
    sigma = 0.61
    [observation]                 # refines the preset it names, for runs observed through it
    preset = "apollo"
    [observation.vehicle]
    sigma_along = 0.021

Only the backend's ``behaviour_keys`` may appear (unknown keys are refused naming FILE:LINE);
tables merge key by key (``tpsim.config.merge_tables``), and the merged table passes the backend's
own checks (types and ranges), an error again naming the overlay's FILE:LINE. The resolved
``scenario.toml`` of a run holds the merged values, so it replays without the overlay.

``[observation]`` does not switch observation on: a run observed through the preset it names
(``--observation apollo``, ``apollo*2``) takes the overlay's parameters in place of the preset's
(the rest of the run's observation kept, its level too); a run observed otherwise, or not at all,
ignores it.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from tpsim.config import key_lines, load_toml, merge_tables, with_line
from tpsim.errors import TpsimError
from tpsim.observation import ObservationConfig, config_from_table, observation_from_table

META_KEYS = ("simulator", "scenario")  # an overlay's own keys beside the behaviour keys
OBSERVATION_KEY = "observation"


@dataclass(frozen=True)
class Overlay:
    """A loaded overlay: its behaviour keys, its observation table and where it came from."""

    path: Path
    simulator: str
    table: dict[str, Any]  # the behaviour keys (no meta keys, no observation)
    observation: (
        dict[str, Any] | None
    )  # ``[observation]``: ``preset`` plus parameters; None if absent
    sha256: str  # of the file's bytes (sweep caches and metadata)
    lines: dict[str, int]  # dotted key -> line, for errors

    def error(self, exc: TpsimError, source: str) -> TpsimError:
        """An error of a table built from this overlay (``"SOURCE: key: ..."``) as ``"FILE:LINE:
        key: ..."``."""
        text = str(exc)
        head = f"{source}: "
        moved = TpsimError(f"{self.path}: {text[len(head) :]}") if text.startswith(head) else exc
        return with_line(moved, str(self.path), self.lines)


def load_overlay(path: str | Path, simulator: str, behaviour_keys: tuple[str, ...]) -> Overlay:
    """Read the overlay at ``path`` for a ``simulator`` scenario whose backend takes
    ``behaviour_keys``."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise TpsimError(f"{path}: no such behaviour overlay") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise TpsimError(f"{path}: cannot read: {exc}") from None
    table = load_toml(path)
    lines = key_lines(text)

    def fail(key: str, what: str) -> TpsimError:
        line = lines.get(key)
        return TpsimError(f"{path}{f':{line}' if line else ''}: {key}: {what}")

    sim = table.pop("simulator", simulator)
    if sim != simulator:
        raise fail("simulator", f"this overlay is for {sim!r}, the scenario runs {simulator!r}")
    fitted_on = table.pop("scenario", None)
    if fitted_on is not None and not isinstance(fitted_on, str):
        raise fail("scenario", f"expected a scenario name, found {fitted_on!r}")
    observation = table.pop(OBSERVATION_KEY, None)
    if observation is not None:
        if not isinstance(observation, dict):
            raise fail(OBSERVATION_KEY, f"expected a table, found {observation!r}")
        try:
            observation_from_table(observation, str(path))  # checked now, applied per run
        except TpsimError as exc:
            raise with_line(exc, str(path), lines) from None
    for key in table:
        if key not in behaviour_keys:
            known = ", ".join(sorted((*behaviour_keys, *META_KEYS, OBSERVATION_KEY)))
            raise fail(key, f"not a behaviour key of a {simulator} scenario (known: {known})")
    return Overlay(
        path=path,
        simulator=simulator,
        table=table,
        observation=observation,
        sha256=hashlib.sha256(path.read_bytes()).hexdigest(),
        lines=lines,
    )


def apply_overlay(table: dict[str, Any], overlay: Overlay) -> dict[str, Any]:
    """The scenario ``table`` with the overlay's behaviour keys merged in (tables key by key)."""
    return merge_tables(table, overlay.table)


def _base(spec: str) -> str:
    head, star, _ = spec.rpartition("*")
    return (head if star else spec).strip()


def refine_observation(
    observation: ObservationConfig, overlay: Overlay | None
) -> ObservationConfig:
    """``observation`` with the overlay's ``[observation]`` parameters when it is the preset the
    overlay names (at any level); otherwise unchanged."""
    if overlay is None or overlay.observation is None or observation.is_identity:
        return observation
    preset = overlay.observation.get("preset", "none")
    if _base(observation.name) != preset:
        return observation
    rest = {k: v for k, v in overlay.observation.items() if k != "preset"}
    refined = config_from_table(rest, str(overlay.path), base=observation, prefix="observation.")
    return replace(refined, name=observation.name)

"""Parameters of the observation model: frozen dataclasses, TOML tables, presets and spec strings.

An ``ObservationConfig`` holds one ``ClassNoise`` per category (vehicle, pedestrian, bicycle,
other), a ``RecorderConfig`` and a ``level`` that multiplies every noise amplitude and rate
(0 = exact tracks, 1 = the parameters as given, 2 = twice as noisy). Spec strings name a
config: ``"none"``, ``"apollo"`` (the shipped preset), ``"path/to/obs.toml"``, each optionally
scaled: ``"apollo*2"``.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Annotated, Any, Literal, get_args

from tpsim.config import Range, at_line, check_in_place, from_table, load_toml, to_table
from tpsim.errors import TpsimError
from tpsim.format.io import MAX_ABS
from tpsim.format.tracks import CATEGORY_NAMES

PRESETS_DIR = Path(__file__).resolve().parent / "presets"
RecorderMode = Literal["none", "fixed", "moving"]
RECORDER_MODES: tuple[str, ...] = get_args(RecorderMode)
# the global level (a spec's *LEVEL, a file's ``level``, their product, train --max-level): 10 x a
# calibrated model is already a sensor that misses or fragments most tracks
LEVEL_RANGE = Range(0, 10)

Metres = Annotated[float, Range(0, 100)]  # [m] a noise amplitude
Seconds = Annotated[float, Range(0, 10)]  # [s] a time jitter
Rate = Annotated[float, Range(0, 1)]  # [1/frame] a probability per frame
Frames = Annotated[float, Range(1, 1e6)]  # [frames]
Coordinate = Annotated[float, Range(-MAX_ABS, MAX_ABS)]  # [m] the format's bound


@dataclass(frozen=True)
class ClassNoise:
    """Perception noise of one class; every value is >= 0 and bounded (``tpsim.config.Range``);
    rates are per frame."""

    # temporally correlated position noise: an AR(1) process per axis in the box's heading frame
    sigma_along: Metres = 0.0  # [m] stationary std along the heading
    sigma_across: Metres = 0.0  # [m] stationary std across the heading
    # lag-1 (one frame, 0.5 s) autocorrelation of that process
    rho: Annotated[float, Range(0, 1, hi_open=True)] = 0.0
    # [1/m] position noise amplitude x (1 + range_gain * range to recorder)
    range_gain: Annotated[float, Range(0, 10)] = 0.0
    # along-track noise that grows with speed: the position is taken at t + tau, tau ~ N(0,
    # time_jitter)
    time_jitter: Seconds = 0.0  # [s]
    # heavy tail: with probability outlier_rate a row jumps along its heading by N(0, outlier_sigma)
    # and along its motion by v * N(0, outlier_time) (a frame stamped far from its true time)
    outlier_rate: Rate = 0.0  # [1/frame]
    outlier_sigma: Metres = 0.0  # [m]
    outlier_time: Seconds = 0.0  # [s]
    # heading: white noise plus a two-state Markov chain "flipped by pi"
    heading_sigma: Annotated[float, Range(0, math.pi)] = 0.0  # [rad]
    flip_on: Rate = 0.0  # [1/frame] probability of entering the flipped state
    flip_off: Rate = 0.0  # [1/frame] probability of leaving it
    # box size: white relative jitter of length, width and height
    size_sigma: Annotated[float, Range(0, 10)] = 0.0  # [fraction of the true size]
    # detection: independent misses (gaps) and track fragmentation (restart under a new id)
    miss_rate: Rate = 0.0  # [1/frame]
    fragment_rate: Rate = 0.0  # [1/frame] hazard that a track ends here and restarts as a new id

    def scaled(self, level: float) -> ClassNoise:
        """Amplitudes and rates times ``level`` (rates capped at 1, ``rho`` and ``range_gain``
        kept)."""
        kept = {"rho", "range_gain"}
        rates = {"outlier_rate", "flip_on", "flip_off", "miss_rate", "fragment_rate"}
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name not in kept:
                v = min(1.0, v * level) if f.name in rates else v * level
            out[f.name] = v
        return ClassNoise(**out)

    @property
    def is_zero(self) -> bool:
        """True when this class is observed exactly."""
        return all(
            getattr(self, f.name) == 0.0
            for f in fields(self)
            if f.name not in ("rho", "range_gain")
        )


@dataclass(frozen=True)
class RecorderConfig:
    """Who records: nobody (``none``: everything is seen), a ``fixed`` point or a ``moving``
    vehicle.

    ``moving`` rides along one vehicle of the traffic (ApolloScape's set-up: a car in the
    traffic, itself not in the data); when it leaves, the next vehicle then present is taken.
    Agents farther than ``range`` [m] are not seen; ``occlusion`` hides agents behind a larger
    box (as seen from the recorder); a track unseen for more than ``reid_after`` frames (out of
    range, occluded, missed) is given a new id when it is seen again, as a tracker would. A
    ``moving`` recorder changes vehicle at the latest after ``ride`` frames (a real recording is
    a sequence of drives, one per file), so it does not sit in a queue for a whole run.
    """

    mode: RecorderMode = "none"
    range: Annotated[float, Range(0, 1e5, lo_open=True)] | None = None  # [m]; None: unlimited
    position: tuple[Coordinate, Coordinate] = (0.0, 0.0)  # [m] of a fixed recorder
    occlusion: bool = False
    # [frames] a moving recorder changes vehicle at the latest after this; None: when it leaves
    reid_after: Frames | None = (
        None  # [frames] a track unseen for longer comes back under a new id; None: never
    )
    ride: Frames | None = None


@dataclass(frozen=True)
class ObservationConfig:
    """The whole observation model: per-class noise, the recorder and a global ``level``."""

    vehicle: ClassNoise = field(default_factory=ClassNoise)
    pedestrian: ClassNoise = field(default_factory=ClassNoise)
    bicycle: ClassNoise = field(default_factory=ClassNoise)
    other: ClassNoise = field(default_factory=ClassNoise)
    recorder: RecorderConfig = field(default_factory=RecorderConfig)
    level: Annotated[float, LEVEL_RANGE] = 1.0
    name: str = "custom"  # what the spec called it ("none", "apollo*2", a path); not a parameter

    def check(self, source: str) -> None:
        """Every value in its range (for a config built in code); messages name the key."""
        check_in_place(self, source)

    def noise(self, category: int) -> ClassNoise:
        """The effective (level-scaled) noise of ``Category`` value ``category``."""
        return getattr(self, CATEGORY_NAMES[category]).scaled(self.level)

    @property
    def is_identity(self) -> bool:
        """True when ``observe`` returns its input unchanged (level 0, or no noise and no
        recorder)."""
        if self.level == 0.0:
            return True
        return self.recorder.mode == "none" and all(
            getattr(self, n).is_zero for n in CATEGORY_NAMES
        )


NONE = ObservationConfig(level=0.0, name="none")


def config_from_table(
    table: dict[str, Any], source: str, base: ObservationConfig | None = None, prefix: str = ""
) -> ObservationConfig:
    """An ``ObservationConfig`` from a TOML table; keys given override ``base`` (default: all zero).

    Top-level keys: ``level`` and the tables ``vehicle``, ``pedestrian``, ``bicycle``, ``other``,
    ``recorder``. Read by ``tpsim.config.from_table``: unknown keys, wrong types and values outside
    their ``Range`` raise ``TpsimError("SOURCE: PREFIXtable.key: ...")`` (``prefix`` is the table's
    own key path, e.g. ``"observation."`` inside a scenario file).
    """
    if not isinstance(table, dict):
        raise TpsimError(
            f"{source}: {prefix.rstrip('.') or 'top level'}: expected a table, found {table!r}"
        )
    merged = to_table(base or ObservationConfig(), keep_none=True)
    del merged["name"]  # what a spec called it, not a key of a file
    for key, value in table.items():
        if key not in merged:
            raise TpsimError(f"{source}: {prefix}{key}: unknown key (known: {', '.join(merged)})")
        merged[key] = (
            {**merged[key], **value}
            if isinstance(value, dict) and isinstance(merged[key], dict)
            else value
        )
    return from_table(ObservationConfig, merged, source, prefix)


def observation_from_table(table: dict[str, Any], source: str) -> ObservationConfig:
    """The ``[observation]`` table of a scenario file: ``preset`` (a spec, default ``"none"``)
    plus any parameter overriding it; errors name ``observation.KEY``."""
    if not isinstance(table, dict):
        raise TpsimError(f"{source}: observation: expected a table, found {table!r}")
    rest = dict(table)
    spec = rest.pop("preset", "none")
    if not isinstance(spec, str):
        raise TpsimError(
            f"{source}: observation.preset: expected a preset name or path, found {spec!r}"
        )
    try:
        base = observation_from_spec(spec)
    except TpsimError as exc:
        raise TpsimError(f"{source}: observation.preset: {exc}") from None
    if not rest:
        return base
    if base.is_identity and base.level == 0.0 and "level" not in rest:
        base = replace(base, level=1.0)  # "none" plus parameters means those parameters at level 1
    # the name stays the preset's spec: a resolved scenario writes it back as ``preset`` with
    # every parameter spelled out, which loads to the same config
    return replace(config_from_table(rest, source, base, prefix="observation."), name=spec)


def config_to_table(config: ObservationConfig) -> dict[str, Any]:
    """The TOML table of ``config`` (every parameter; ``name`` and unlimited (``None``) values,
    which are the defaults and TOML files do not carry, left out)."""
    table = to_table(config)
    del table["name"]
    return {"level": table.pop("level"), **table}


def load_config(path: str | os.PathLike[str]) -> ObservationConfig:
    """Read an observation TOML file (the output of ``tpsim calibrate`` or a hand-written one)."""
    path = Path(path)
    if not path.exists():
        raise TpsimError(f"{path}: no such observation file")
    table = load_toml(path)
    try:
        return replace(config_from_table(table, str(path)), name=str(path))
    except TpsimError as exc:
        raise at_line(exc, path) from None


def list_presets() -> list[str]:
    """Names of the shipped presets (``none`` plus ``presets/*.toml``), sorted."""
    return sorted({"none", *(p.stem for p in PRESETS_DIR.glob("*.toml"))})


def preset(name_or_path: str) -> ObservationConfig:
    """``"none"``, a shipped preset name (``"apollo"``) or a path to a ``.toml`` file."""
    if name_or_path == "none":
        return NONE
    if name_or_path.endswith(".toml") or "/" in name_or_path or os.sep in name_or_path:
        return load_config(name_or_path)
    path = PRESETS_DIR / f"{name_or_path}.toml"
    if not path.is_file():
        raise TpsimError(
            f"unknown observation preset {name_or_path!r} (known: {', '.join(list_presets())}; or "
            "a path to a .toml file)"
        )
    return replace(load_config(path), name=name_or_path)


def observation_from_spec(spec: str) -> ObservationConfig:
    """The config a spec string names: ``PRESET`` or ``PRESET*LEVEL`` (``"apollo*2"``,
    ``"obs.toml*0.5"``).

    ``LEVEL`` multiplies the preset's own level; ``none`` at any level is the identity.
    """
    text = spec.strip()
    base, star, factor = text.rpartition("*")
    if not star:
        base, factor = text, ""
    if not base.strip() or (star and not factor.strip()):
        raise TpsimError(
            f"observation spec {spec!r}: expected PRESET or PRESET*LEVEL (e.g. apollo*2)"
        )
    config = preset(base.strip())
    if star:
        try:
            level = float(factor)
        except ValueError:
            raise TpsimError(
                f"observation spec {spec!r}: level {factor.strip()!r} is not a number"
            ) from None
        LEVEL_RANGE.check(level, f"observation spec {spec!r}: level")
        LEVEL_RANGE.check(
            config.level * level,
            f"observation spec {spec!r}: level {level:g} x the preset's {config.level:g}",
        )
        config = replace(config, level=config.level * level)
    return replace(config, name=text)

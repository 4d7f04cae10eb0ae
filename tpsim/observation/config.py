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
import tomllib
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

from tpsim.errors import TpsimError
from tpsim.format.tracks import CATEGORY_NAMES

PRESETS_DIR = Path(__file__).resolve().parent / "presets"
RECORDER_MODES = ("none", "fixed", "moving")


@dataclass(frozen=True)
class ClassNoise:
    """Perception noise of one class; every value is >= 0 and finite; rates are per frame."""

    # temporally correlated position noise: an AR(1) process per axis in the box's heading frame
    sigma_along: float = 0.0  # [m] stationary std along the heading
    sigma_across: float = 0.0  # [m] stationary std across the heading
    rho: float = 0.0  # lag-1 (one frame, 0.5 s) autocorrelation of that process, in [0, 1)
    range_gain: float = 0.0  # [1/m] position noise amplitude x (1 + range_gain * range to recorder)
    # along-track noise that grows with speed: the position is taken at t + tau, tau ~ N(0, time_jitter)
    time_jitter: float = 0.0  # [s]
    # heavy tail: with probability outlier_rate a row jumps along its heading by N(0, outlier_sigma)
    # and along its motion by v * N(0, outlier_time) (a frame stamped far from its true time)
    outlier_rate: float = 0.0  # [1/frame]
    outlier_sigma: float = 0.0  # [m]
    outlier_time: float = 0.0  # [s]
    # heading: white noise plus a two-state Markov chain "flipped by pi"
    heading_sigma: float = 0.0  # [rad]
    flip_on: float = 0.0  # [1/frame] probability of entering the flipped state
    flip_off: float = 0.0  # [1/frame] probability of leaving it
    # box size: white relative jitter of length, width and height
    size_sigma: float = 0.0  # [fraction of the true size]
    # detection: independent misses (gaps) and track fragmentation (restart under a new id)
    miss_rate: float = 0.0  # [1/frame]
    fragment_rate: float = 0.0  # [1/frame] hazard that a track ends here and restarts as a new id

    def check(self, where: str) -> None:
        """Raise ``TpsimError("WHERE.key: ...")`` for a negative, non-finite or out-of-range value."""
        for f in fields(self):
            _check_number(getattr(self, f.name), f"{where}.{f.name}")
        if self.rho >= 1.0:
            raise TpsimError(f"{where}.rho: must be below 1, not {self.rho!r}")
        for name in ("outlier_rate", "flip_on", "flip_off", "miss_rate", "fragment_rate"):
            if getattr(self, name) > 1.0:
                raise TpsimError(f"{where}.{name}: a probability per frame must be at most 1, not {getattr(self, name)!r}")

    def scaled(self, level: float) -> ClassNoise:
        """Amplitudes and rates times ``level`` (rates capped at 1, ``rho`` and ``range_gain`` kept)."""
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
        return all(getattr(self, f.name) == 0.0 for f in fields(self) if f.name not in ("rho", "range_gain"))


@dataclass(frozen=True)
class RecorderConfig:
    """Who records: nobody (``none``: everything is seen), a ``fixed`` point or a ``moving`` vehicle.

    ``moving`` rides along one vehicle of the traffic (ApolloScape's set-up: a car in the
    traffic, itself not in the data); when it leaves, the next vehicle then present is taken.
    Agents farther than ``range`` [m] are not seen; ``occlusion`` hides agents behind a larger
    box (as seen from the recorder); a track unseen for more than ``reid_after`` frames (out of
    range, occluded, missed) is given a new id when it is seen again, as a tracker would. A
    ``moving`` recorder changes vehicle at the latest after ``ride`` frames (a real recording is
    a sequence of drives, one per file), so it does not sit in a queue for a whole run.
    """

    mode: str = "none"
    range: float = math.inf  # [m]
    position: tuple[float, float] = (0.0, 0.0)  # [m] of a fixed recorder
    occlusion: bool = False
    reid_after: float = math.inf  # [frames] a track unseen for longer comes back under a new id
    ride: float = math.inf  # [frames] a moving recorder changes vehicle at the latest after this

    def check(self, where: str) -> None:
        """Raise ``TpsimError("WHERE.key: ...")`` for an unknown mode or a bad range."""
        if self.mode not in RECORDER_MODES:
            raise TpsimError(f"{where}.mode: unknown recorder mode {self.mode!r} (one of: {', '.join(RECORDER_MODES)})")
        if math.isnan(self.range) or self.range <= 0:
            raise TpsimError(f"{where}.range: must be a positive number of metres (inf = unlimited), not {self.range!r}")
        if math.isnan(self.ride) or self.ride < 1:
            raise TpsimError(f"{where}.ride: must be at least 1 frame (inf = until its vehicle leaves), not {self.ride!r}")
        if math.isnan(self.reid_after) or self.reid_after < 1:
            raise TpsimError(f"{where}.reid_after: must be at least 1 frame (inf = never), not {self.reid_after!r}")
        for i, v in enumerate(self.position):
            if not math.isfinite(v):
                raise TpsimError(f"{where}.position[{i}]: must be finite, not {v!r}")


@dataclass(frozen=True)
class ObservationConfig:
    """The whole observation model: per-class noise, the recorder and a global ``level``."""

    vehicle: ClassNoise = field(default_factory=ClassNoise)
    pedestrian: ClassNoise = field(default_factory=ClassNoise)
    bicycle: ClassNoise = field(default_factory=ClassNoise)
    other: ClassNoise = field(default_factory=ClassNoise)
    recorder: RecorderConfig = field(default_factory=RecorderConfig)
    level: float = 1.0
    name: str = "custom"  # what the spec called it ("none", "apollo*2", a path); not a parameter

    def check(self, where: str) -> None:
        """Validate every value; messages name the key (``WHERE: vehicle.sigma_along: ...``)."""
        _check_number(self.level, f"{where}: level")
        for name in CATEGORY_NAMES:
            getattr(self, name).check(f"{where}: {name}")
        self.recorder.check(f"{where}: recorder")

    def noise(self, category: int) -> ClassNoise:
        """The effective (level-scaled) noise of ``Category`` value ``category``."""
        return getattr(self, CATEGORY_NAMES[category]).scaled(self.level)

    @property
    def is_identity(self) -> bool:
        """True when ``observe`` returns its input unchanged (level 0, or no noise and no recorder)."""
        if self.level == 0.0:
            return True
        return self.recorder.mode == "none" and all(getattr(self, n).is_zero for n in CATEGORY_NAMES)


NONE = ObservationConfig(level=0.0, name="none")


def _check_number(v: Any, where: str) -> None:
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise TpsimError(f"{where}: expected a number, found {v!r}")
    if not math.isfinite(v):
        raise TpsimError(f"{where}: must be finite, not {v!r}")
    if v < 0:
        raise TpsimError(f"{where}: must not be negative, not {v!r}")


def _from_dataclass_table(cls: type, table: Any, source: str, prefix: str) -> Any:
    if not isinstance(table, dict):
        raise TpsimError(f"{source}: {prefix.rstrip('.')}: expected a table, found {table!r}")
    known = {f.name: f for f in fields(cls)}
    kwargs: dict[str, Any] = {}
    for key, value in table.items():
        if key not in known or key == "name":
            names = ", ".join(sorted(k for k in known if k != "name"))
            raise TpsimError(f"{source}: {prefix}{key}: unknown key (known: {names})")
        default = getattr(cls(), key)
        where = f"{source}: {prefix}{key}"
        if isinstance(default, bool):
            if not isinstance(value, bool):
                raise TpsimError(f"{where}: expected true or false, found {value!r}")
        elif isinstance(default, float):
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TpsimError(f"{where}: expected a number, found {value!r}")
            value = float(value)
        elif isinstance(default, str):
            if not isinstance(value, str):
                raise TpsimError(f"{where}: expected a string, found {value!r}")
        elif isinstance(default, tuple):
            if not (isinstance(value, list | tuple) and len(value) == 2
                    and all(isinstance(x, int | float) and not isinstance(x, bool) for x in value)):
                raise TpsimError(f"{where}: expected two numbers [x, y], found {value!r}")
            value = (float(value[0]), float(value[1]))
        kwargs[key] = value
    return cls(**kwargs)


def config_from_table(
    table: dict[str, Any], source: str, base: ObservationConfig | None = None, prefix: str = ""
) -> ObservationConfig:
    """An ``ObservationConfig`` from a TOML table; keys given override ``base`` (default: all zero).

    Top-level keys: ``level`` and the tables ``vehicle``, ``pedestrian``, ``bicycle``, ``other``,
    ``recorder``. Unknown keys, wrong types, negative or non-finite values raise
    ``TpsimError("SOURCE: PREFIXtable.key: ...")`` (``prefix`` is the table's own key path,
    e.g. ``"observation."`` inside a scenario file).
    """
    base = base or ObservationConfig()
    sections = (*CATEGORY_NAMES, "recorder")
    out = base
    for key, value in table.items():
        if key == "level":
            _check_number(value, f"{source}: {prefix}level")
            out = replace(out, level=float(value))
        elif key in sections:
            cls = RecorderConfig if key == "recorder" else ClassNoise
            given = _from_dataclass_table(cls, value, source, f"{prefix}{key}.")
            merged = replace(getattr(out, key), **{k: getattr(given, k) for k in value})
            out = replace(out, **{key: merged})
        else:
            raise TpsimError(f"{source}: {prefix}{key}: unknown key (known: level, {', '.join(sections)})")
    check_where = f"{source}: {prefix.rstrip('.')}" if prefix else source
    for name in CATEGORY_NAMES:
        getattr(out, name).check(f"{check_where}{'.' if prefix else ': '}{name}")
    out.recorder.check(f"{check_where}{'.' if prefix else ': '}recorder")
    return out


def observation_from_table(table: dict[str, Any], source: str) -> ObservationConfig:
    """The ``[observation]`` table of a scenario file: ``preset`` (a spec, default ``"none"``)
    plus any parameter overriding it; errors name ``observation.KEY``."""
    if not isinstance(table, dict):
        raise TpsimError(f"{source}: observation: expected a table, found {table!r}")
    rest = dict(table)
    spec = rest.pop("preset", "none")
    if not isinstance(spec, str):
        raise TpsimError(f"{source}: observation.preset: expected a preset name or path, found {spec!r}")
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
    """The TOML table of ``config`` (every parameter; ``name`` and unlimited (inf) values, which
    are the defaults and TOML files do not carry, left out)."""
    table: dict[str, Any] = {"level": config.level}
    for name in (*CATEGORY_NAMES, "recorder"):
        sub = getattr(config, name)
        values = {f.name: getattr(sub, f.name) for f in fields(sub)}
        table[name] = {k: list(v) if isinstance(v, tuple) else v for k, v in values.items()
                       if not (isinstance(v, float) and math.isinf(v))}
    return table


def load_config(path: str | os.PathLike[str]) -> ObservationConfig:
    """Read an observation TOML file (the output of ``tpsim calibrate`` or a hand-written one)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise TpsimError(f"{path}: no such observation file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise TpsimError(f"{path}: cannot read: {exc}") from None
    try:
        table = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise TpsimError(f"{path}: invalid TOML: {exc}") from None
    return replace(config_from_table(table, str(path)), name=str(path))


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
        raise TpsimError(f"unknown observation preset {name_or_path!r} (known: {', '.join(list_presets())}; or a path to a .toml file)")
    return replace(load_config(path), name=name_or_path)


def observation_from_spec(spec: str) -> ObservationConfig:
    """The config a spec string names: ``PRESET`` or ``PRESET*LEVEL`` (``"apollo*2"``, ``"obs.toml*0.5"``).

    ``LEVEL`` multiplies the preset's own level; ``none`` at any level is the identity.
    """
    text = spec.strip()
    base, star, factor = text.rpartition("*")
    if not star:
        base, factor = text, ""
    if not base:
        raise TpsimError(f"observation spec {spec!r}: expected PRESET or PRESET*LEVEL (e.g. apollo*2)")
    config = preset(base.strip())
    if factor:
        try:
            level = float(factor)
        except ValueError:
            raise TpsimError(f"observation spec {spec!r}: level {factor!r} is not a number") from None
        _check_number(level, f"observation spec {spec!r}: level")
        config = replace(config, level=config.level * level)
    return replace(config, name=text)

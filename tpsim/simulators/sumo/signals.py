"""Signal timing of a SUMO scenario: the network's traffic-light programs, retimed, as an additional
file.

The network's own programs (read with sumolib) are rewritten with the scenario's ``SignalConfig``
under programID ``tpsim``; SUMO makes the program it loads last the active one, so the file
replaces the built timing without touching the network.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

from tpsim.simulators.sumo.config import SignalConfig

SIGNALS_FILE = "signals.add.xml"  # beside the route file (runner.sumo_command loads it)
PROGRAM_ID = "tpsim"


def is_green(state: str) -> bool:
    """A phase that shows some green and no yellow (a yellow phase only clears the junction)."""
    return any(c in "Gg" for c in state) and not any(c in "yY" for c in state)


def signals_xml(net: Any, signals: SignalConfig) -> str | None:
    """The ``<additional>`` text of every light's retimed program (no element on a network without
    traffic lights), or None for the default timing (no file)."""
    if signals.is_default:
        return None
    lines = []
    for tl in sorted(net.getTrafficLights(), key=lambda t: t.getID()):
        programs = tl.getPrograms()
        if not programs:
            continue
        prog = programs[sorted(programs)[0]]
        kind = prog.getType() if signals.program == "network" else signals.program
        offset = prog.getOffset() if signals.offset is None else signals.offset
        lines.append(
            f"    <tlLogic id={quoteattr(tl.getID())} type={quoteattr(str(kind))} "
            f'programID="{PROGRAM_ID}" '
            f'offset="{float(offset):g}">'
        )
        for ph in prog.getPhases():
            duration = float(ph.duration)
            extra = ""
            if is_green(ph.state):
                duration *= signals.green_scale
                if kind == "actuated":
                    lo, hi = min(signals.min_green, duration), max(signals.max_green, duration)
                    extra = f' minDur="{lo:.6g}" maxDur="{hi:.6g}"'
            elif signals.yellow is not None and any(c in "yY" for c in ph.state):
                duration = signals.yellow
            lines.append(
                f'        <phase duration="{duration:.6g}" state={quoteattr(ph.state)}{extra}/>'
            )
        lines.append("    </tlLogic>")
    return "<additional>\n" + "\n".join(lines) + "\n</additional>\n"


def write_signals(net: Any, signals: SignalConfig, folder: Path) -> Path | None:
    """Write ``folder/SIGNALS_FILE`` for ``signals`` (see ``signals_xml``); its path, or None for
    the default timing (``runner.sumo_command`` loads the file exactly when the timing is not the
    default)."""
    text = signals_xml(net, signals)
    if text is None:
        return None
    path = folder / SIGNALS_FILE
    folder.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path

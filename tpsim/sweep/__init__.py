"""Stress tests: every model on every (scenario, density, seed) cell, with a report and plots.

``run_sweep(Sweep(...))`` is the entry point (``tpsim sweep`` on the command line); the
submodules import their heavy dependencies (matplotlib, ray, the simulators) lazily.
"""

from tpsim.sweep.config import Sweep, default_config, load_sweep, resolve_sweep
from tpsim.sweep.run import run_demo_sweep, run_sweep

__all__ = ["Sweep", "default_config", "load_sweep", "resolve_sweep", "run_demo_sweep", "run_sweep"]

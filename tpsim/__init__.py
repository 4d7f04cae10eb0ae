"""tpsim: trajectory prediction of heterogeneous traffic.

Layers, each importing only from those above it in this list (``tests/test_layers.py``):
``errors``, ``config`` (TOML configs), ``toml_writer``, ``resources`` (shipped data) -> ``format``
(the trajectory text format) -> ``observation`` (sensor model) -> ``simulators`` (SUMO, highway-env)
-> ``datasets`` (windows, splits) -> ``models`` (predictors) -> ``metrics`` (scores) ->
``cli`` / ``envs`` / ``sweep`` on top.
"""

__version__ = "0.1.0"

from tpsim.envs.registration import register_envs as _register_envs  # noqa: E402

_register_envs()  # gymnasium ids only (strings); nothing heavy is imported

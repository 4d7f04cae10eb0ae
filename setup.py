"""Packaging layout (metadata lives in pyproject.toml).

The scenarios and SUMO networks stay in the repository's top-level ``scenarios/`` and
``sumo_nets/`` folders; the wheel ships them as package data under ``tpsim/_data/`` (found at
run time through ``importlib.resources``, see ``tpsim/resources.py``).
"""

from setuptools import find_packages, setup

DATA = {"tpsim._data.scenarios": "scenarios", "tpsim._data.sumo_nets": "sumo_nets"}

setup(
    packages=[*find_packages(include=["tpsim", "tpsim.*"]), *DATA],
    package_dir=DATA,
    package_data={
        "tpsim": ["py.typed", "pretrained/*.safetensors", "pretrained/*.json", "observation/presets/*.toml"],
        "tpsim._data.scenarios": ["*.toml", "behaviour/*.toml"],
        "tpsim._data.sumo_nets": ["*.xml", "*.netccfg", "README.md"],
    },
)

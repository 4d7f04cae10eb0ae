"""Shared fixtures: tiny hand-made trajectory files and the real data's location."""

from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.datasets.splits import apollo_dir

# Two frames, three agents, ApolloScape's 10 columns (CRLF like the real files).
TINY = (
    "0 1 1 10.000 20.000 1.000 4.500 1.800 1.500 0.000\r\n"
    "0 2 3 5.000 5.000 1.000 0.500 0.500 1.700 1.571\r\n"
    "1 1 1 12.000 20.000 1.000 4.500 1.800 1.500 0.000\r\n"
    "1 2 3 5.000 5.600 1.000 0.500 0.500 1.700 1.571\r\n"
    "1 7 4 0.000 0.000 1.000 1.800 0.600 1.500 -3.000\r\n"
)


@pytest.fixture
def tiny_file(tmp_path: Path) -> Path:
    p = tmp_path / "tiny.txt"
    p.write_bytes(TINY.encode())
    return p


@pytest.fixture(scope="session")
def real_train() -> Path:
    """The real prediction_train folder (CI has ../shared beside the clone)."""
    path = apollo_dir() / "prediction_train"
    assert path.is_dir(), f"real data expected at {path} (set TPSIM_APOLLO_DIR)"
    return path

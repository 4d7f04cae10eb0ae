from __future__ import annotations

from pathlib import Path

import pytest

from tpsim.datasets import split_files
from tpsim.errors import TpsimError


def test_split_every_fifth_file_by_name() -> None:
    files = [Path(f"f{i:02d}.txt") for i in reversed(range(12))]
    test = split_files(files, "test")
    train = split_files(files, "train")
    assert [p.name for p in test] == ["f04.txt", "f09.txt"]
    assert len(train) == 10 and not set(train) & set(test)
    assert len(split_files(files, "all")) == 12


def test_unknown_split() -> None:
    with pytest.raises(TpsimError, match="unknown split"):
        split_files([], "val")


def test_real_split_sizes(real_train: Path) -> None:
    from tpsim.format import find_track_files

    files = find_track_files(real_train)
    assert len(split_files(files, "test")) == 10
    assert len(split_files(files, "train")) == 43
    assert split_files(files, "test")[0].name == sorted(p.name for p in files)[4]

"""Shared fixtures of the Python conformance suite: the one list of packaged FMUs (fmus/fmus.txt)."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def fmu_ids():
    ids = []
    for line in (ROOT / "fmus" / "fmus.txt").read_text().splitlines():
        line = line.strip()
        if line and not line.startswith("#"):
            ids.append(line.split()[0])
    return ids


def fmu_path(fmu_id):
    p = ROOT / "fmus" / f"{fmu_id}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run scripts/package first (scripts/test does)")
    return p

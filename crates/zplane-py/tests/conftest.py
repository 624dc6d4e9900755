"""Shared fixtures: the golden file of the seeds (shared/golden beside the
repository), and the repository's paths."""

import json
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parents[3]
GOLDEN = REPO.parent / "shared" / "golden" / "seed-golden.json"
DIAGRAMS = REPO / "examples" / "diagrams"


@pytest.fixture(scope="session")
def golden():
    """The golden records by id (``002.4.5.4.K_range`` …)."""
    if not GOLDEN.exists():
        pytest.fail(f"the golden file {GOLDEN} is missing (shared/ must be beside the repository)")
    return {r["id"]: r for r in json.loads(GOLDEN.read_text())}


def rel_close(a, b, rel):
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300)

"""Shared fixture: the packaged FMU, built here with ``cargo build --release`` and
``target/release/edgt package`` unless EDGT_FMU names one."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MODEL_IDENTIFIER = "EncasedDifferentialGearbox"


@pytest.fixture(scope="session")
def fmu(tmp_path_factory):
    given = os.environ.get("EDGT_FMU")
    if given:
        return Path(given)
    subprocess.run(["cargo", "build", "--release", "--quiet"], cwd=ROOT, check=True)
    out = tmp_path_factory.mktemp("fmu")
    done = subprocess.run(
        [str(ROOT / "target/release/edgt"), "package", "--out", str(out), "--json"],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    )
    info = json.loads(done.stdout)
    assert info["model_identifier"] == MODEL_IDENTIFIER
    return Path(info["fmu"])



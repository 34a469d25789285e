"""Shared helpers: the flowcert program (FLOWCERT_CLI, set by ctest) to compare with, and
small point files written to a temporary folder."""

import json
import os
import subprocess
from pathlib import Path

import pytest


def _cli_path():
    path = os.environ.get("FLOWCERT_CLI")
    if not path or not Path(path).exists():
        pytest.fail("FLOWCERT_CLI must name the flowcert program (ctest sets it)")
    return path


class Cli:
    """Runs `flowcert ARGS...`; json() parses a --json - document from stdout."""

    def __init__(self):
        self.path = _cli_path()

    def run(self, *args, expect=0):
        result = subprocess.run([self.path, *map(str, args)], capture_output=True, text=True)
        assert result.returncode == expect, result.stderr
        return result

    def json(self, *args):
        return json.loads(self.run(*args).stdout)

    def error(self, *args):
        """The message after 'flowcert: error: ' of a command that must exit with status 2."""
        stderr = self.run(*args, expect=2).stderr.strip()
        prefix = "flowcert: error: "
        assert stderr.startswith(prefix), stderr
        return stderr[len(prefix):]


@pytest.fixture(scope="session")
def cli():
    return Cli()


@pytest.fixture
def write_points(tmp_path):
    """write_points(rows, name="points.xyz") -> path of a file with one row per line."""
    def write(rows, name="points.xyz"):
        path = tmp_path / name
        path.write_text("".join(" ".join(str(v) for v in row) + "\n" for row in rows))
        return str(path)
    return write


@pytest.fixture
def source_dir():
    return Path(os.environ.get("FLOWCERT_SOURCE_DIR", Path(__file__).resolve().parents[2]))

"""Shared set-up of the Python module's tests: the built module and CLI, run from a scratch folder."""
import json
import os
import subprocess

import pytest

locomod = pytest.importorskip("locomod", reason="the locomod Python module is not built (docs/python.md)")

CLI = os.environ["LOCOMOD_CLI"]


def cli_json(*args):
    """What `locomod ARGS` prints, parsed as one JSON document."""
    out = subprocess.run([CLI, *args], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def cli_error(*args):
    """The message of a failing `locomod ARGS` (its stderr without the 'locomod: error: ' prefix)."""
    run = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert run.returncode != 0
    return run.stderr.strip().splitlines()[-1].removeprefix("locomod: error: ")

"""The module itself (python/module.cpp): its version is the command line's."""
import subprocess

from conftest import CLI, locomod


def test_version_matches_the_command_line():
    printed = subprocess.run([CLI, "--version"], check=True, capture_output=True, text=True).stdout.strip()
    assert locomod.__version__ in printed

"""Every code block of docs/python.md runs as written, from the repository's root."""
import os
import re
import subprocess
from pathlib import Path

import pytest

from conftest import locomod  # noqa: F401  (skips the file where the module is not built)

DOC = Path(__file__).resolve().parents[2] / "docs" / "python.md"
BLOCKS = re.findall(r"^```(python|sh)\n(.*?)^```$", DOC.read_text(), flags=re.S | re.M)


@pytest.mark.parametrize("kind,code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_block_runs(kind, code):
    if kind == "python":
        exec(compile(code, str(DOC), "exec"), {})
    else:
        env = dict(os.environ)
        build_python = env["PYTHONPATH"].split(os.pathsep)[0]
        # The page's `export PYTHONPATH=$PWD/build/python` names an in-tree build folder.
        script = code.replace("$PWD/build/python", build_python)
        subprocess.run(["bash", "-euo", "pipefail", "-c", script], check=True, env=env)


def test_the_page_has_blocks():
    assert len(BLOCKS) >= 6

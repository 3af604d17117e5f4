"""docs/python.md's walk-through, run as a script: its ```python blocks in order, in a fresh
directory (the plot is skipped there when matplotlib is missing)."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR


def walkthrough_code():
    text = (SOURCE_DIR / "docs" / "python.md").read_text(encoding="utf-8")
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    return blocks


def test_the_walkthrough_runs_as_a_script(tmp_path):
    blocks = walkthrough_code()
    assert len(blocks) >= 4
    script = tmp_path / "walkthrough.py"
    script.write_text("\n".join(blocks), encoding="utf-8")
    run = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=dict(os.environ), capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert (tmp_path / "samples.csv").exists() and (tmp_path / "FIT_ward.json").exists()

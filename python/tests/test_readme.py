"""The README's Python quick start runs as written (so the README cannot show code that fails)."""

import os
import re

REPO = os.environ.get("REPLAN_SOURCE_DIR") or os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_readme_python_block_runs(tmp_path, monkeypatch):
    with open(os.path.join(REPO, "README.md")) as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
    assert blocks, "README.md has no ```python block"
    monkeypatch.chdir(tmp_path)
    scope = {}
    exec(compile(blocks[0], "README.md (python block)", "exec"), scope)
    assert scope["run"].success
    assert scope["run"].global_path.shape[1] == 2
    assert (tmp_path / "run.png").stat().st_size > 1000

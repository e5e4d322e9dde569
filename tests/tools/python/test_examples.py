# The examples of docs/python.md run, and the document shows them as they are.
import importlib.util
import json
import os
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLES = ROOT / "tools" / "python" / "examples"


def run(script, *args):
    result = subprocess.run([sys.executable, str(script), *args], capture_output=True, text=True,
                            env=dict(os.environ), timeout=600)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_docs_show_the_examples_verbatim():
    doc = (ROOT / "docs" / "python.md").read_text()
    for name in ("random_policy.py", "ppo_torch.py"):
        body = (EXAMPLES / name).read_text()
        start = body.index("\nimport ")  # from the imports on, past the shebang and docstring
        assert body[start + 1:] in doc, f"docs/python.md does not show {name} as it is"


def test_random_policy_example_counts_episodes():
    out = run(EXAMPLES / "random_policy.py", "--worlds", "64", "--steps", "250", "--threads", "1")
    assert "env-steps/s" in out
    counts = dict(part.rsplit(" ", 1) for part in out.strip().split("episodes: ")[1].split(", "))
    assert set(counts) == {"success", "collision", "lost", "diverged"}
    assert counts["diverged"] == "0"  # the shipped scenarios never diverge
    assert sum(int(n) for n in counts.values()) >= 64  # every world ended an episode in 250 steps


@pytest.mark.skipif(importlib.util.find_spec("torch") is None, reason="python3-torch not installed")
def test_ppo_example_runs_updates():
    out = run(EXAMPLES / "ppo_torch.py", "--worlds", "16", "--steps", "64", "--updates", "2",
              "--threads", "1")
    lines = [line for line in out.splitlines() if line.startswith("update ")]
    assert len(lines) == 2 and lines[1].startswith("update 2: 2048 steps"), out


def test_benchmark_script_reports_both_loops():
    out = run(ROOT / "tools" / "python" / "bench_vector_env.py", "--worlds", "64", "--steps", "10",
              "--repeats", "1", "--threads", "1", "--json")
    result = json.loads(out)
    assert result["cpp_steps_per_s"] > 0 and result["python_steps_per_s"] > 0
    assert result["python_over_cpp"] > 0 and result["worlds"] == 64

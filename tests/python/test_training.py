"""locomod.train and locomod.evaluate do what `locomod train` and `locomod eval` do."""
import json

from conftest import CLI, locomod
import subprocess


def test_train_gives_the_command_lines_weights(tmp_path):
    job = tmp_path / "job.json"
    job.write_text(json.dumps({"name": "py-base", "behaviour": "base", "iterations": 5, "rollouts": 4,
                               "rollout_seconds": 3, "seed": 11}))
    subprocess.run([CLI, "train", str(job), "--out", str(tmp_path / "cli"), "--quiet"], check=True)
    seen = []
    result = locomod.train(str(job), progress=seen.append)
    with open(tmp_path / "cli" / "best_mean.json") as f:
        expected = json.load(f)
    assert list(result["best_mean"].weights) == expected["weights"]
    assert [p["iteration"] for p in seen] == [0, 1, 2, 3, 4]
    assert result["curve"] == [p["mean"] for p in seen]
    assert result["best_mean"].behaviour == "base"


def test_evaluate_returns_the_report(tmp_path):
    plan = tmp_path / "plan.json"
    plan.write_text(json.dumps({
        "format": "locomod.eval", "version": 1, "name": "py-eval",
        "controller": "weights/morf/base.json",
        "cases": [{"name": "walk", "scene": "base", "seconds": 2, "seeds": [1, 2]}]}))
    report = locomod.evaluate(str(plan), out=str(tmp_path / "out"))
    with open(tmp_path / "out" / "report.json") as f:
        written = json.load(f)
    report.pop("out")
    assert report == written
    assert (tmp_path / "out" / "report.html").exists()

"""locomod.rollout gives what `locomod rollout --json` prints; the GIL is released while it runs."""
import threading

import numpy as np
import pytest

from conftest import cli_error, cli_json, locomod

CASES = [("morf", "base"), ("morf", "obstacle"), ("morf", "pipe"),
         ("quad", "base"), ("quad", "obstacle"), ("quad", "posture")]


@pytest.mark.parametrize("robot,scene", CASES)
def test_metrics_identical_to_the_command_line(robot, scene):
    weights = f"weights/{robot}/base.json"
    expected = cli_json("rollout", "--robot", robot, "--scene", scene, "--controller", weights,
                        "--seconds", "2", "--seed", "7", "--json")
    got = locomod.rollout(weights, scene, robot=robot, seconds=2, seed=7)
    assert got == expected


def test_modules_removals_and_traces():
    got = locomod.rollout("weights/morf/base.json", "obstacle", modules=["weights/morf/obstacle.json"],
                          seconds=2, seed=3, remove=[("obstacle", 1.5)], traces=True)
    expected = cli_json("rollout", "--scene", "obstacle", "--controller", "weights/morf/base.json",
                        "--module", "weights/morf/obstacle.json", "--seconds", "2", "--seed", "3",
                        "--remove-module", "obstacle@1.5", "--json")
    traces = got.pop("traces")
    assert got == expected
    steps = got["steps"]
    assert traces["t"].shape == (steps,)
    assert traces["targets"].shape == (steps, 18)
    assert traces["positions"].shape == (steps, 18)
    assert traces["poses"].shape[0] == steps and traces["poses"].shape[2] == 7
    assert np.all(np.diff(traces["t"]) > 0)


def test_errors_are_exceptions_with_the_command_lines_message():
    message = cli_error("rollout", "--scene", "no_such_scene", "--controller", "weights/morf/base.json")
    with pytest.raises(Exception) as caught:
        locomod.rollout("weights/morf/base.json", "no_such_scene")
    assert str(caught.value) == message


def test_the_gil_is_released_while_a_rollout_runs():
    # Another Python thread keeps counting only if the rollout does not hold the GIL.
    counted = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counted[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = counted[0]
        locomod.rollout("weights/morf/base.json", "base", seconds=3)
        during = counted[0] - before
    finally:
        stop.set()
        counter.join()
    assert during > 1000

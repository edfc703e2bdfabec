"""locomod.Env driven by locomod.Controller from Python walks as the in-process rollout does."""
import numpy as np
import pytest

from conftest import locomod


def test_the_base_controller_fed_from_python_matches_the_rollout():
    env = locomod.Env("morf", "base", seconds=10)
    controller = locomod.Controller("weights/morf/base.json", robot="morf")
    seed = 5
    frame, info = env.reset(seed)
    controller.reset(seed)
    truncated = terminated = False
    steps = 0
    while not (terminated or truncated):
        frame, reward, terminated, truncated, info = env.step(controller.step(frame))
        steps += 1
    assert not terminated, info["failure"]
    walked = env.metrics()
    rollout = locomod.rollout("weights/morf/base.json", "base", seconds=10, seed=seed)
    assert rollout["distance_m"] > 0.5
    assert walked["distance_m"] == pytest.approx(rollout["distance_m"], rel=0.01)
    # Stepped in run_rollout's order, the episode is the rollout itself, metric for metric.
    assert walked == {k: v for k, v in rollout.items() if k in walked}
    assert steps == round(10 / env.control_dt)


def test_wrong_target_count_is_refused():
    env = locomod.Env("quad", "base")
    env.reset(0)
    with pytest.raises(ValueError, match="targets, robot 'quad' has 12 joints"):
        env.step(np.zeros(5))

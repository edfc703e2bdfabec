"""Robots, scenes and weight sets as Python objects (python/data.cpp)."""
import json

from conftest import locomod


def test_robots_scenes_and_weights_as_objects():
    robot = locomod.robot("morf")
    assert (robot.legs, robot.joints) == (6, 18)
    assert len(robot.joint_names) == 18
    w = locomod.weights("weights/morf/base.json")
    assert w.behaviour == "base" and w.weights.shape == (60,)
    scene = locomod.scene("obstacle", set={"plate_height": 0.05})
    assert scene.parameters["plate_height"] == 0.05


def test_a_weight_set_saves_as_the_file_it_was_read_from(tmp_path):
    w = locomod.weights("weights/morf/obstacle.json")
    w.save(str(tmp_path / "copy.json"))
    with open("weights/morf/obstacle.json") as f, open(tmp_path / "copy.json") as g:
        assert json.load(f)["weights"] == json.load(g)["weights"]
    assert list(locomod.weights(str(tmp_path / "copy.json")).weights) == list(w.weights)

"""Sensor frames as dicts, both ways (python/sensor_frame.cpp)."""
import pytest

from conftest import locomod

KEYS = {"time_s", "roll", "pitch", "yaw", "position", "velocity", "has_target", "heading_error",
        "optic_distance", "optic_hit", "foot_contact", "foot_slip_speed"}


def test_a_frame_has_every_field_and_one_entry_per_leg():
    env = locomod.Env("quad", "base")
    frame, _ = env.reset(0)
    assert set(frame) == KEYS
    assert frame["position"].shape == (3,)
    assert frame["foot_contact"].shape == (4,)


def test_a_frame_the_controller_cannot_read_is_refused():
    env = locomod.Env("morf", "base")
    controller = locomod.Controller("weights/morf/base.json")
    frame, _ = env.reset(0)
    assert controller.step(frame).shape == (18,)
    missing = dict(frame)
    del missing["yaw"]
    with pytest.raises(KeyError):
        controller.step(missing)
    too_many = dict(frame, foot_contact=[0] * 40, foot_slip_speed=[0.0] * 40)
    with pytest.raises(ValueError, match="one entry per leg"):
        controller.step(too_many)

"""Which observers a synthesis solves: the config's (every one on the thesis head, the default
RUIO direction and the PI observer on any other), plus those a controller asks for."""

from __future__ import annotations

import pytest

from tiago_ftc.cli.common import synthesis_config
from tiago_ftc.config.controller import ControllerConfig, required_observers
from tiago_ftc.config.loader import CONFIG_ROOT, load_robot
from tiago_ftc.config.models import SynthesisConfig
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis, is_stored
from tiago_ftc.synthesis.stage import design_units, every_observer, resolve_observers


def test_the_thesis_head_solves_every_observer_another_head_what_its_controllers_use(synth_cfg):
    assert resolve_observers(synth_cfg) == every_observer()
    robot = load_robot(CONFIG_ROOT / "robot" / "heads" / "pr2.yaml")
    cfg = synthesis_config(None, robot)
    assert resolve_observers(cfg) == ["ruio-tilt", "pio"]
    assert resolve_observers(cfg, ["ruio-literal"]) == ["ruio-tilt", "ruio-literal", "pio"]
    units = design_units(cfg, [], resolve_observers(cfg))
    assert [u.observer for u in units] == ["ruio-tilt", "pio"]


def test_a_controllers_observer_is_named_by_its_direction(synth_cfg):
    ctrls = [
        ControllerConfig(name="a", law="pdc", variant="weighted-bryson", observer="ruio"),
        ControllerConfig(name="b", law="pdc", variant="weighted-bryson", observer="pio"),
        ControllerConfig(
            name="c",
            law="pdc",
            variant="weighted-bryson",
            observer="none",
            estimator="none",
            compensate_fault=False,
        ),
        ControllerConfig(name="d", law="pdc", variant="weighted-bryson", observer="ruio-literal"),
    ]
    assert required_observers(synth_cfg, ctrls) == ["ruio-tilt", "pio", "ruio-literal"]


def test_an_observer_asked_for_later_is_solved_alone(robot_cfg, synth_cfg, tmp_path):
    """A stored synthesis without an observer a controller needs gets that one added, the
    stored designs kept as they are (the same bits); one it has is not solved again."""
    cfg = synth_cfg.model_copy(
        update={
            "all_observers": ["pio"],
            "variants": {"weighted-bryson": synth_cfg.variants["weighted-bryson"]},
        }
    )
    first = ensure_synthesis(robot=robot_cfg, synthesis=cfg, variants=[], out=tmp_path)
    assert set(first.result.observers) == {"pio"} and not first.cached
    assert is_stored(robot_cfg, cfg, [], tmp_path)
    second = ensure_synthesis(
        robot=robot_cfg, synthesis=cfg, variants=[], out=tmp_path, observers=["ruio-literal"]
    )
    assert set(second.result.observers) == {"pio", "ruio-literal"} and not second.cached
    assert (second.result.observers["pio"].L == first.result.observers["pio"].L).all()
    third = ensure_synthesis(
        robot=robot_cfg, synthesis=cfg, variants=[], out=tmp_path, observers=["ruio-literal"]
    )
    assert third.cached


def test_an_unknown_observer_in_the_config_is_refused(synth_cfg):
    data = synth_cfg.model_dump(mode="json") | {"all_observers": ["ruio-sideways"]}
    with pytest.raises(ValueError, match="all_observers"):
        SynthesisConfig.model_validate(data)

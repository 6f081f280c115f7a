import copy
from pathlib import Path

import pytest
import yaml

from stochgram.pipeline.config import ConfigError, validate_config

ROOT = Path(__file__).resolve().parents[1]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def load(name):
    return yaml.safe_load((ROOT / "config" / name).read_text())


@pytest.mark.parametrize("name", ["config.yaml", "quick.yaml"])
def test_shipped_configs_are_valid(name):
    validate_config(load(name), SCHEMA)


def broken(edit):
    cfg = copy.deepcopy(load("config.yaml"))
    edit(cfg)
    return cfg


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda c: c["uav"].update(eps=0.0), "uav.eps"),
        (lambda c: c["uav"].update(eps=-1e-3), "uav.eps"),
        (lambda c: c["uav"]["noise_levels"].__setitem__(1, -0.1), "uav.noise_levels.1"),
        (lambda c: c["uav"].update(builds="many"), "uav.builds"),
        (lambda c: c["uav"].update(dt=0), "uav.dt"),
        (lambda c: c["uav"]["x0"].update(theta="north"), "uav.x0.theta"),
        (lambda c: c["uav"].update(states_of_interest=["speed"]), "uav.states_of_interest.0"),
        (lambda c: c.update(seed=-3), "seed"),
        (lambda c: c.update(typo_key=1), "typo_key"),
        (lambda c: c.pop("seed"), "seed"),
        (lambda c: c["wing"]["meshes"].update({"fine mesh": {}}), "wing.meshes"),
        (lambda c: c["uav"].update(builds=4.0), "uav.builds"),  # a float, not an integer
        (lambda c: c["placement"].update(sensors=[1, 2.0]), "placement.sensors.1"),
        (lambda c: c["wing"].update(mesh="fine"), "wing.mesh"),
        (
            lambda c: c["wing"]["mesh_study"].update(meshes=["paper", "coarse"]),
            "wing.mesh_study.meshes.1",
        ),
        (lambda c: c["placement"].update(layout_r=21), "placement.layout_r"),
        (lambda c: c["wing"]["pod_study"].update(builds=1), "wing.pod_study.builds"),
        (lambda c: c["literature"]["mohren2018"].update(folds=1), "literature.mohren2018.folds"),
        (
            lambda c: c["literature"]["mohren2018"].update(disturbance=[0.3]),
            "literature.mohren2018.disturbance",
        ),
        (lambda c: c["literature"]["weber"].update(r=[]), "literature.weber.r"),
        (lambda c: c["literature"]["veins"].update(design="F"), "literature.veins.design"),
        (
            lambda c: c["literature"]["veins"]["curves"].append({"name": "x"}),
            "literature.veins.curves.5.points",
        ),
    ],
)
def test_bad_config_names_the_key(edit, key):
    with pytest.raises(ConfigError, match=f"config key '{key}'"):
        validate_config(broken(edit), SCHEMA)


def test_a_partial_config_gets_every_default():
    """Only the seed and one changed key: the validator fills in the rest from the schema,
    whose defaults are the shipped config's values."""
    partial = {"seed": 3, "uav": {"builds": 7, "x0": {"theta": 0.2}}}
    validate_config(partial, SCHEMA)
    assert partial["uav"]["x0"]["theta"] == 0.2 and partial["uav"]["x0"]["W_x"] == 0.35
    partial["uav"]["x0"]["theta"] = load("config.yaml")["uav"]["x0"]["theta"]
    full = load("config.yaml")
    assert partial["uav"]["builds"] == 7 and partial["seed"] == 3
    partial["uav"]["builds"], partial["seed"] = full["uav"]["builds"], full["seed"]
    assert partial == full

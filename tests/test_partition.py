"""Partitioning by activity: a light seat on a quarter car is a one-way coupling; cutting it and
running the quarter car and the seat separately reproduces the whole model."""

import numpy as np
import pytest
from click.testing import CliRunner

import powerbond
from powerbond.cli import main
from powerbond.reduction.partition import partition, run_partition

SEAT = "examples/quarter_car_seat.yaml"


def test_the_seat_is_cut_from_the_body_and_driven_by_its_velocity():
    model = powerbond.load(SEAT)
    split = partition(model.graph, model.activity(bonds=True), threshold=0.01)
    (cut,) = split.cuts
    assert (cut.junction, cut.far) == ("body_v", "seat_f") and cut.share < 0.01
    driving, driven = split.subsystems
    assert {"body", "wheel", "tyre", "spring"} <= set(driving.elements)
    assert {"seat", "cushion"} <= set(driven.elements) and "body" not in driven.elements
    assert str(driven.elements[cut.source].laws["flow"]) == "body_v_f"   # the recorded body velocity


def test_the_subsystems_run_separately_match_the_whole_model(tmp_path):
    done = run_partition(powerbond.load(SEAT), threshold=0.01, out=tmp_path, settings={})
    assert len(done.files) == 2
    for rows in done.agreements:
        assert rows and all(a.nrmse < 0.01 and a.r2 > 0.999 for a in rows)
    seat = powerbond.load(done.files[1]).simulate()
    whole = powerbond.load(SEAT).simulate()
    assert np.max(np.abs(seat["seat.f"] - whole["seat.f"])) < 0.02 * np.ptp(whole["seat.f"])


def test_a_strongly_coupled_model_is_not_split(tmp_path):
    model = powerbond.load("examples/half_car.yaml")
    split = partition(model.graph, model.activity(10.0, bonds=True), threshold=0.01)
    assert len(split.subsystems) == 1


def test_the_partition_command(tmp_path):
    result = CliRunner().invoke(main, ["partition", SEAT, "--threshold", "0.01", "--out", str(tmp_path / "parts")])
    assert result.exit_code == 0, result.output
    assert "cut bond 11 [body_v, seat_f]" in result.output
    for path in sorted((tmp_path / "parts").glob("*.yaml")):
        assert CliRunner().invoke(main, ["check", str(path)]).exit_code == 0
    assert CliRunner().invoke(main, ["partition", SEAT, "--threshold", "2", "--out", str(tmp_path)]).exit_code == 2

"""The command line: the contract of the core issue, exit codes, bad input corpus, blow-ups."""

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from powerbond.cli import main

EXAMPLES = Path(__file__).parent.parent / "examples"
BAD = sorted((Path(__file__).parent / "bad_models").glob("*.yaml")) + sorted(
    (Path(__file__).parent / "bad_causality").glob("*.yaml"))


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_simulate_writes_the_contract_columns(tmp_path):
    out = tmp_path / "out.csv"
    result = run("simulate", EXAMPLES / "half_car.yaml", "--t-end", 10, "--out", out)
    assert result.exit_code == 0, result.output
    frame = pd.read_csv(out)
    assert list(frame.columns[:5]) == ["t", "spring_f.q", "spring_r.q", "body.p", "body_J.p"]
    for element in ("road_f", "spring_f", "damper_f", "body", "body_J"):
        for suffix in ("e", "f", "power"):
            assert f"{element}.{suffix}" in frame.columns
    assert frame["t"].iloc[-1] == pytest.approx(10.0) and len(frame) == 1001
    powers = frame[[c for c in frame.columns if c.endswith(".power")]].to_numpy()
    assert np.max(np.abs(powers.sum(axis=1))) < 1e-6 * np.max(np.abs(powers))
    # a source that delivers power shows negative power
    assert frame["road_f.power"].min() < 0


def test_simulate_parquet_plot_set_and_bonds(tmp_path):
    out, plot = tmp_path / "out.parquet", tmp_path / "plot.png"
    result = run("simulate", EXAMPLES / "half_car.yaml", "--t-end", 3, "--method", "rk4", "--dt", 1e-3,
                 "--set", "v=2", "--set", "h=0.05", "--out", out, "--plot", plot, "--signals", "body.p,spring_f.e",
                 "--bonds")
    assert result.exit_code == 0, result.output
    frame = pd.read_parquet(out)
    assert "bond16.power" in frame.columns
    # with v = 2 the rear wheel meets the bump at (a + b)/v = 1 s
    rear = frame.set_index("t")["road_r.f"]
    assert rear[rear.index < 1.0 - 1e-9].abs().max() == 0 and rear[(rear.index > 1.0) & (rear.index < 1.15)].abs().max() > 0
    assert plot.stat().st_size > 1000


def test_linearize_json_contract():
    result = run("linearize", EXAMPLES / "half_car.yaml", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert set(data) >= {"states", "inputs", "A", "B", "C", "D", "eigenvalues"}
    assert data["inputs"] == ["road_f", "road_r"]
    assert np.array(data["A"]).shape == (4, 4) and np.array(data["B"]).shape == (4, 2)
    assert all(len(pair) == 2 for pair in data["eigenvalues"])
    # every mode of the passive car decays
    assert all(re < 0 for re, _ in data["eigenvalues"])


def test_check_and_equations_and_latex():
    result = run("check", EXAMPLES / "gear_pair.yaml")
    assert result.exit_code == 0 and "derivative causality" in result.output and "J_out" in result.output
    result = run("equations", EXAMPLES / "resistor_loop.yaml")
    assert result.exit_code == 0 and "algebraic loop" in result.output and "d(coil.p)/dt" in result.output
    assert "\\begin{align}" in run("equations", EXAMPLES / "dc_motor.yaml", "--latex").output


@pytest.mark.parametrize("path", BAD, ids=[p.stem for p in BAD])
def test_bad_input_exits_2_with_a_message_naming_the_culprit(path):
    expected = re.match(r"# expect: (.*)", path.read_text().splitlines()[0]).group(1).strip()
    result = run("check", path)
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output
    first = expected.split(": ", 1)[-1] if expected.startswith("line") else expected
    assert first.split(" (")[0][:40] in result.output, (expected, result.output)


def test_missing_file_and_bad_options_exit_2(tmp_path):
    assert run("check", tmp_path / "none.yaml").exit_code == 2
    assert run("simulate", EXAMPLES / "half_car.yaml", "--set", "nope=1").exit_code == 2
    assert run("simulate", EXAMPLES / "half_car.yaml", "--set", "v=fast").exit_code == 2
    assert run("simulate", EXAMPLES / "half_car.yaml", "--method", "magic").exit_code == 2
    result = run("simulate", EXAMPLES / "half_car.yaml", "--plot", tmp_path / "p.png", "--signals", "body.x")
    assert result.exit_code == 2 and "body.x" in result.output


def test_blow_up_exits_1_names_time_and_states_and_keeps_what_was_computed(tmp_path):
    out = tmp_path / "partial.csv"
    result = run("simulate", EXAMPLES / "unstable.yaml", "--method", "rk4", "--dt", 0.001, "--out", out)
    assert result.exit_code == 1
    assert "t = " in result.output and "cap.q" in result.output
    frame = pd.read_csv(out)
    assert 5 < len(frame) < 1001 and np.all(np.isfinite(frame["cap.q"]))


def test_draw_dot_always_and_png_when_graphviz_exists(tmp_path):
    dot = tmp_path / "g.dot"
    assert run("draw", EXAMPLES / "half_car.yaml", "--out", dot).exit_code == 0
    text = dot.read_text()
    assert "lvee" in text and "tee" in text and text.count("->") == 16
    png = tmp_path / "g.png"
    result = run("draw", EXAMPLES / "half_car.yaml", "--out", png)
    if shutil.which("dot"):
        assert result.exit_code == 0 and png.stat().st_size > 1000
    else:
        assert result.exit_code == 1 and "apt-get install graphviz" in result.output


@pytest.mark.parametrize("name", ["half_car", "half_car_hinged", "gear_pair", "resistor_loop", "dc_motor"])
def test_every_example_checks_and_simulates(name, tmp_path):
    path = EXAMPLES / f"{name}.yaml"
    assert run("check", path).exit_code == 0
    result = run("simulate", path, "--out", tmp_path / "o.csv")
    assert result.exit_code == 0, result.output


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_example_checks_and_simulates_from_the_cli(path, tmp_path):
    """Exit code 0 for `check` and for `simulate` of every shipped example (unstable.yaml: 1, by design)."""
    assert run("check", path).exit_code == 0
    out = tmp_path / "out.csv"
    result = run("simulate", path, "--out", out)
    expected = 1 if path.stem == "unstable" else 0
    assert result.exit_code == expected, result.output
    assert len(pd.read_csv(out)) > 1

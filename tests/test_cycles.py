"""Drive cycles: the shipped traces against their published duration, distance and top speed,
and every kind of bad CSV against the message it must give (file, line, column)."""

import numpy as np
import pytest

from powerbond.errors import ModelError
from powerbond.vehicles.cycles import CYCLES, Cycle, load_cycle

KMH = 1 / 3.6  # m/s per km/h
MPH = 0.44704  # m/s per mph

# Published values (EPA dynamometer schedules; UN ECE GTR No. 15 for WLTC class 3b):
# name: (duration [s], distance range [km], max speed [km/h] and tolerance)
PUBLISHED = {
    "udds": (1369, (11.99 * 0.995, 11.99 * 1.005), (91.2, 0.2)),     # 7.45 mi, 56.7 mph
    "hwfet": (765, (16.45, 16.51), (96.4, 0.2)),                     # 10.26 mi, 59.9 mph
    "us06": (600, (12.89 * 0.995, 12.89 * 1.005), (129.2, 0.3)),     # 8.01 mi, 80.3 mph
    "wltc3b": (1800, (23.27 * 0.995, 23.27 * 1.005), (131.3, 0.3)),
}


@pytest.mark.parametrize("name", sorted(PUBLISHED))
def test_a_shipped_cycle_has_its_published_duration_distance_and_top_speed(name):
    duration, (low, high), top = PUBLISHED[name]
    cycle = load_cycle(name)
    assert cycle.name == name
    assert cycle.duration == duration and cycle.time[0] == 0
    assert np.all(np.diff(cycle.time) == 1.0)
    assert low <= cycle.distance / 1000 <= high
    assert cycle.max_speed / KMH == pytest.approx(top[0], abs=top[1])
    assert cycle.speed[0] == 0 and cycle.speed[-1] == 0 and np.all(cycle.speed >= 0)


def test_the_shipped_names_are_the_four_cycles_and_are_taken_without_case():
    assert set(CYCLES) == set(PUBLISHED)
    assert load_cycle(" UDDS ").distance == load_cycle("udds").distance


def test_properties_of_a_hand_made_cycle():
    cycle = Cycle("ramp", [0.0, 10.0, 20.0], [0.0, 10.0, 0.0])   # a triangle: 100 m
    assert cycle.duration == 20.0 and cycle.distance == 100.0 and cycle.max_speed == 10.0
    assert cycle.speed_at(5.0) == 5.0 and cycle.speed_at(25.0) == 0.0
    assert np.allclose(cycle.speed_at([2.5, 12.5]), [2.5, 7.5])
    with pytest.raises(ValueError):
        cycle.speed[0] = 1.0                                       # read-only


def write(tmp_path, text, name="trace.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize("column, factor", [("speed", 1.0), ("speed_mph", MPH), ("Speed_KMH", KMH)])
def test_a_csv_file_in_m_s_mph_or_km_h(tmp_path, column, factor):
    path = write(tmp_path, f"Time,{column},other\n0,0,x\n\n1,10,y\n3,20,z\n")
    cycle = load_cycle(path)
    assert cycle.name == "trace"
    assert np.allclose(cycle.speed, [0.0, 10 * factor, 20 * factor])
    assert cycle.distance == pytest.approx((5 + 30) * factor)
    assert load_cycle(str(path)).duration == 3.0


def message(source):
    with pytest.raises(ModelError) as caught:
        load_cycle(source)
    return str(caught.value)


def test_an_unknown_cycle_name_lists_the_shipped_ones():
    text = message("nedc")
    assert "unknown drive cycle 'nedc'" in text
    assert all(name in text for name in CYCLES)


def test_a_missing_file_is_named(tmp_path):
    text = message(tmp_path / "absent.csv")
    assert "absent.csv" in text and "no such file" in text


def test_a_missing_column_lists_the_columns_present(tmp_path):
    path = write(tmp_path, "t,velocity,grade\n0,0,0\n1,1,0\n")
    text = message(path)
    assert str(path) in text and "line 1" in text
    assert "no speed column" in text and "columns: t, velocity, grade" in text
    assert "no time column" in message(write(tmp_path, "s,speed\n0,0\n1,1\n"))


def test_a_non_numeric_cell_is_named_by_line_and_column(tmp_path):
    path = write(tmp_path, "t,speed\n0,0\n1,fast\n2,1\n")
    text = message(path)
    assert str(path) in text and "line 3" in text and "column 'speed'" in text and "'fast' is not a number" in text


def test_a_non_finite_cell_is_named_by_line_and_column(tmp_path):
    path = write(tmp_path, "t,speed\n0,0\n1,2\nnan,1\n")
    text = message(path)
    assert str(path) in text and "line 4" in text and "column 't'" in text and "'nan' is not a finite number" in text
    assert "line 2" in message(write(tmp_path, "t,speed\n0,inf\n1,2\n"))


def test_a_negative_speed_is_named_by_line(tmp_path):
    path = write(tmp_path, "t,speed_kmh\n0,0\n1,5\n2,-3\n3,0\n")
    text = message(path)
    assert str(path) in text and "line 4" in text and "column 'speed_kmh'" in text and "-3 is negative" in text


def test_a_time_that_does_not_increase_is_named_by_line(tmp_path):
    path = write(tmp_path, "t,speed\n0,0\n1,1\n1,2\n2,0\n")
    text = message(path)
    assert str(path) in text and "line 4" in text and "increase strictly: 1 then 1" in text


@pytest.mark.parametrize("times, line, step", [
    ([0, 1, 2, 3, 15, 16], 6, "12 s from t = 3 to t = 15"),       # over 10 s
    ([0, 1, 2, 3, 9, 10], 6, "6 s from t = 3 to t = 9"),          # over 5 median steps (1 s)
])
def test_a_gap_in_time_is_named_by_line(tmp_path, times, line, step):
    path = write(tmp_path, "t,speed\n" + "".join(f"{t},1\n" for t in times))
    text = message(path)
    assert str(path) in text and f"line {line}" in text and "gap" in text and step in text


def test_every_problem_of_a_file_is_reported_at_once(tmp_path):
    path = write(tmp_path, "t,speed\n0,0\n2,-1\n1,3\n")
    text = message(path)
    assert "2 problems" in text and "line 3" in text and "line 4" in text

"""The four-speed planetary automatic (parts/gearbox_planetary.yaml, seed 003 §VII) against hand
calculations: each gear's ratio from the Willis equations and each clutch's torque from the lever's
static balance; the drag torque in neutral from a nodal analysis of the gear set solved here with
scipy; the park/drive engagement's stall torque from the converter's curves; a clutch-to-clutch
1-2 upshift's torque and inertia phases and its energy against the kinetic energies by hand."""

import math

import numpy as np
import pytest
from scipy.optimize import fsolve

from pathlib import Path

import powerbond
from powerbond.modelfile import loads_graph

H, G = 1.889, 2.311           # the part's ring/sun ratios of sets 1 and 2
R_FD = 3.945                  # final_drive.yaml
CLUTCHES = {"F": "forward", "L": "low_reverse", "B": "band", "D": "direct", "R": "reverse"}


def model(text: str) -> powerbond.Model:
    return powerbond.Model(loads_graph(text)[0])


def pressures(applied: str, *, start: float | None = None) -> str:
    """Line pressure on the clutches named in ``applied`` (a ramp over 0.3 s from ``start``)."""
    on = "1.0e6" if start is None else f'"1.0e6*clamp((t - {start})/0.3, 0, 1)"'
    return ", ".join(f"pressure_{c}: {on if c in applied else 0}" for c in CLUTCHES)


# ---- the gears, by hand ------------------------------------------------------------------------
# Willis: w_s1 + h w_rc = (1 + h) w_out, w_s2 + g w_out = (1 + g) w_rc (rc: ring 1 = carrier 2).
# With the input torque T on the members the gear's clutches drive, the lever's balance (sun, ring,
# carrier torques 1 : h : -(1 + h) in set 1, 1 : g : -(1 + g) in set 2) gives each clutch's torque.
HAND = {  # gear: clutches, input/output speed ratio, clutch torque per unit input torque
    "1": ("FL", 1 + H, {"F": 1.0, "L": H}),
    "2": ("FB", (1 + G + H) / (1 + G), {"F": 1.0, "B": H / (1 + G)}),
    "3": ("FD", 1.0, {"F": 1 / (1 + H), "D": H / (1 + H)}),
    "4": ("DB", G / (1 + G), {"D": 1.0, "B": 1 / (1 + G)}),
    "R": ("RL", -G, {"R": 1.0, "L": 1 + G}),
}


@pytest.mark.parametrize("gear", list(HAND))
def test_each_gear_ratio_and_clutch_torques_by_hand(gear):
    clutches, ratio, share = HAND[gear]
    result = model(f"""
name: gear_rig
submodels:
  gearbox:
    file: lib:gearbox_planetary
    parameters: {{T_open: 0, T_0: 0, c_drag: 0, T_fs0: 0, c_fs: 0}}
    signals: {{vehicle_speed: 0, throttle: 0, {pressures(clutches)}}}
elements:
  engine: {{type: Sf, flow: 100}}
  load: {{type: R, resistance: 2.0}}
bonds:
  - [engine, gearbox.input]
  - [gearbox.output, load]
""").simulate(2.0, method="rk4", dt=1e-4, output_dt=0.01)
    w_out = float(result["gearbox.output_speed"][-1])
    assert 100.0 / w_out == pytest.approx(ratio, rel=1e-9)
    input_torque = 2.0 * w_out / ratio            # the load's torque back through the gear (power balance)
    for clutch, name in CLUTCHES.items():
        hold = abs(float(result[f"gearbox.{name}.hold"][-1]))
        if clutch in clutches:
            assert float(result[f"gearbox.{name}.stuck"][-1]) == 1.0
            assert hold == pytest.approx(share[clutch] * abs(input_torque), rel=1e-6)
        else:
            assert float(result[f"gearbox.{name}.stuck"][-1]) == 0.0


# ---- park/drive engagement, brake on (the seed's validation case) --------------------------------
EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def engagement(*, alpha_b: float = 0.015, t_engage: float = 0.5, t_end: float = 2.5, dt: float = 1e-4):
    """examples/planetary_engagement.yaml: the engine at idle (80 rad/s) turns the converter's
    impeller, the turbine the gear set; the half shafts (with their lash) end at braked wheels."""
    return powerbond.load(EXAMPLES / "planetary_engagement.yaml").simulate(
        t_end, method="rk4", dt=dt, output_dt=1e-3, params={"t_engage": t_engage, "final_drive.alpha_b": alpha_b})


def converter_turbine_torque(w_t: float, w_i: float = 80.0) -> float:
    """torque_converter.yaml's static curves, read here from its tables."""
    sr = w_t / w_i
    capacity = np.interp(sr, [0, 0.5, 0.8, 0.9, 0.95, 1.0], [4.0e-3, 3.8e-3, 3.0e-3, 2.0e-3, 1.1e-3, 0])
    ratio = np.interp(sr, [0, 0.5, 0.8, 0.85, 2.0], [2.0, 1.55, 1.1, 1.0, 1.0])
    return float(ratio * capacity * w_i * w_i)


def test_neutral_drag_torque_from_a_nodal_analysis_of_the_gear_set():
    """In neutral every pack is open and drags, T = T_open tanh(w/w_open) (T_open = 1 N m, w_open =
    20 rad/s); with the output held the massless members turn at w_rc = -w_s1/h and
    w_s2 = -(1 + g) w_s1/h. Balances (torques on each member; e1, e2 the sets' sun torques):
    sun 1 -e1 + T_F = 0; r1c2 -h e1 + (1 + g) e2 - T_L + T_D = 0; sun 2 -e2 - T_B + T_R = 0;
    turbine T_t(w_t/w_i) - T_F - T_D - T_R - 1.5 tanh(w_t) - 0.005 w_t = 0. The output's torque
    (1 + h) e1 - g e2 reaches each half shaft times R_FD/2 (the seed's torque offset before the
    engagement, Fig. 14)."""
    drag = lambda w: 1.0 * math.tanh(w / 20.0)  # noqa: E731

    def residuals(z):
        w_t, w_s1 = z
        w_rc, w_s2 = -w_s1 / H, -(1 + G) * w_s1 / H
        T_F, T_D, T_R = drag(w_t - w_s1), drag(w_t - w_rc), drag(w_t - w_s2)
        T_L, T_B = drag(w_rc), drag(w_s2)
        e1, e2 = T_F, T_R - T_B
        return [-H * e1 + (1 + G) * e2 - T_L + T_D,
                converter_turbine_torque(w_t) - T_F - T_D - T_R - 1.5 * math.tanh(w_t) - 0.005 * w_t]

    w_t, w_s1 = fsolve(residuals, [78.0, 30.0], xtol=1e-13)
    w_s2 = -(1 + G) * w_s1 / H
    e1, e2 = drag(w_t - w_s1), drag(w_t - w_s2) - drag(w_s2)
    shaft = ((1 + H) * e1 - G * e2) * R_FD / 2
    result = engagement(t_engage=1e9, t_end=4.0, dt=2e-4)
    assert float(result["turbine_speed"][-1]) == pytest.approx(w_t, rel=1e-5)
    assert float(result["gearbox.sun1_inertia.f"][-1]) == pytest.approx(w_s1, rel=1e-4)
    assert float(result["shaft_torque"][-1]) == pytest.approx(shaft, rel=1e-4)
    assert 2.0 < shaft < 8.0   # a few N m: the drag, not a clutch


def test_engagement_holds_the_converters_stall_torque_and_the_lash_unloads_the_shafts():
    """Forward and low/reverse ramp to line pressure from 0.5 s: the turbine stops and the converter
    stalls, T_t = TR(0) c(0) w_i^2 = 2 x 4e-3 x 80^2 = 51.2 N m, times the first gear's 1 + h and
    R_FD/2 at each held half shaft. On the way the shaft torque overshoots; with the lash it falls to
    a few N m (the splines' oil film) while the shafts cross their free play (the seed's
    high-amplitude oscillation), without it the torque reverses through the shafts, more than twice
    as far."""
    stall = 2.0 * 4e-3 * 80.0 ** 2 * (1 + H) * R_FD / 2
    runs = {}
    for alpha_b in (0.015, 0.0):
        result = engagement(alpha_b=alpha_b)
        runs[alpha_b] = result
        torque = np.asarray(result["shaft_torque"])
        assert torque[-1] == pytest.approx(stall, rel=1e-5)
        assert torque.max() > 2.0 * stall                      # the engagement's overshoot
        assert float(result["gearbox.forward.stuck"][-1]) == float(result["gearbox.low_reverse.stuck"][-1]) == 1.0
    t = np.asarray(runs[0.015]["t"])
    lash, stiff = (np.asarray(runs[a]["shaft_torque"]) for a in (0.015, 0.0))
    after = t > 0.55
    in_play = after & (np.asarray(runs[0.015]["shaft_spring_torque"]) == 0.0)
    assert in_play.sum() >= 10                                 # at least 10 ms in the free play
    assert np.abs(lash[in_play]).max() < 5.0                   # only the splines' oil film (c_free) there
    play = np.abs(np.asarray(runs[0.015]["final_drive.lash.q"])) - 0.015
    assert np.count_nonzero(np.diff(np.sign(play[after])) != 0) >= 2   # out of contact and back in
    assert stiff[after].min() < -20.0 and lash[after].min() > 0.5 * stiff[after].min()   # less reversal: the play unloads


# ---- a 1-2 upshift under power -------------------------------------------------------------------
@pytest.fixture(scope="module")
def upshift():
    """examples/planetary_upshift.yaml: engine torque and inertia, the gear set, a shaft spring to the
    car's inertia at the gearbox output; the schedule calls 2nd at 1 s."""
    return powerbond.load(EXAMPLES / "planetary_upshift.yaml").simulate(activity="energy")


def test_upshift_has_a_torque_phase_and_an_inertia_phase(upshift):
    """The schedule calls 2nd at 1 s: the band (on-coming) fills for 50 ms and ramps while the
    low/reverse clutch (off-going) still holds: the torque phase, the output torque falling below
    even the 2nd gear's (the two clutches fight: the torque hole). Once low/reverse lets go the band
    slips and pulls the engine down from the 1st gear's speed to the 2nd's: the inertia phase, the
    engine's kinetic energy lifting the output torque above the 2nd gear's, until the band locks."""
    t, w_e, w_out, w_eb = (np.asarray(upshift[n]) for n in ("t", "engine_speed", "gearbox.output_speed",
                                                              "gearbox.block_inertia.f"))
    torque = np.asarray(upshift["output_torque"])
    before, after = t.searchsorted(1.0), len(t) - 1
    # the reaction members are held by the engine block, which pitches on its mounts: w_rc = w_eb in
    # 1st, w_s2 = w_eb in 2nd, and the Willis equations give the input's speed
    assert w_e[before] == pytest.approx((1 + H) * w_out[before] - H * w_eb[before], rel=1e-9)
    assert w_e[after] == pytest.approx(((1 + G + H) * w_out[after] - H * w_eb[after]) / (1 + G), rel=1e-9)
    second_gear_torque = torque[after]
    lock = float(upshift.event_times("gearbox.band.lock")[0])
    release = float(upshift.event_times("gearbox.low_reverse.unlock_forward")[0]
                    if len(upshift.event_times("gearbox.low_reverse.unlock_forward"))
                    else upshift.event_times("gearbox.low_reverse.unlock_backward")[0])
    assert 1.05 < release < lock < 1.5
    torque_phase = (t > 1.0) & (t < release)
    inertia_phase = (t > release) & (t < lock)
    assert torque[torque_phase].min() < 0.5 * second_gear_torque
    assert torque[inertia_phase].max() > 2.0 * second_gear_torque
    i_release, i_lock = t.searchsorted(release), t.searchsorted(lock)
    assert w_e[i_release] / w_out[i_release] == pytest.approx(1 + H, rel=0.02)   # the ratio changes only now
    assert w_e[i_lock] / w_out[i_lock] == pytest.approx((1 + G + H) / (1 + G), rel=0.01)


def test_upshift_energy_against_the_kinetic_energies_by_hand(upshift):
    """The engine's work = the change of 1/2 J w^2 of every inertia (from the speeds, by hand) and of
    1/2 k q^2 of the springs + what every resistance and clutch took, each of those >= 0."""
    def kinetic(i):
        speeds = {"engine_inertia": 0.2, "gearbox.input_inertia": 0.04, "gearbox.sun1_inertia": 0.006,
                  "gearbox.output_inertia": 0.05, "vehicle_inertia": 8.0, "gearbox.block_inertia": 10.0}
        energy = sum(0.5 * J * float(upshift[f"{n}.f"][i]) ** 2 for n, J in speeds.items())
        return energy + 0.5 * 6000 * float(upshift["shaft.q"][i]) ** 2 + 0.5 * 1e5 * float(upshift["gearbox.mount.q"][i]) ** 2

    work = -float(upshift["energy:engine"][-1])          # energy into the source is minus its work
    resistances = ("drag", "output_drag", "mount_damping", "shaft_damping", "road_load", *CLUTCHES.values(),
                   *(c + "_drag" for c in CLUTCHES.values()))
    dissipated = {n: float(upshift[f"energy:{n}"][-1]) for n in upshift.element_names
                  if n.split(".")[-1] in resistances}
    assert len(dissipated) == 15
    assert all(value >= -1e-9 for value in dissipated.values()), dissipated
    assert dissipated["gearbox.band"] > 100.0            # the inertia phase's slip
    assert work == pytest.approx(kinetic(-1) - kinetic(0) + sum(dissipated.values()), rel=1e-6)

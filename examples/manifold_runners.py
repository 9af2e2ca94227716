"""Seed 003's three-state manifold (§IV, its ref. [17]): plenum and runner temperatures after a
throttle tip-in, with and without backflow from the cylinders (docs/control-oriented.md §14).

    python examples/manifold_runners.py [--out docs/figures/manifold_runners.png]

The three-state manifold (intake_manifold_runners.yaml: plenum V_p = 1.7 L, runners V_r = 0.8 L, one
pressure) between a throttle flow that steps up 75 % at 50 ms (a tip-in from 40 kPa) and the
speed-density port flow of examples/manifold_response.py, W_n = c p / T_r (the sedan's 2.0 L engine
at 200 rad/s, the charge at the runners' temperature). With backflow, the cylinders push back
W_bf = f_bf W_n (f_bf = 0.10, chosen) of charge at T_bf = 500 K into the runners, which the port
takes in again at T_r. Each run starts at its steady state (the closed form below), so only the
tip-in moves it.

Steady state, W_pr = W_i = W_n = W (c_p = kappa c_v; h_p = K_hp W^0.75, h_r = K_hr (W + W_bf)^0.75):
    T_p = (c_p W T_a + h_p T_wp) / (c_p W + h_p)
    T_r = (c_p W T_p + c_p W_bf T_bf + h_r T_wr) / (c_p (W + W_bf) + h_r),   p = W T_r / c
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import numpy as np

PARTS = Path(__file__).resolve().parent.parent / "src" / "powerbond" / "vehicles" / "parts"
PART = PARTS / "intake_manifold_runners.yaml"
R_AIR = 287.05
C_PORT = 0.95 * 0.002 * 200.0 / (4 * math.pi * R_AIR)   # [kg K/(s Pa)]: W_n = C_PORT p / T_r
P_0, T_STEP, STEP = 40000.0, 0.05, 1.75                 # tip-in: the throttle flow x 1.75 at 50 ms
F_BF = 0.10                                              # backflow share of the net port flow (chosen)


def part_values(**overrides: float) -> dict[str, float]:
    """The part's parameters (the file's values, ``overrides`` applied)."""
    import powerbond

    return powerbond.load(PART).parameter_values(overrides or None)


def steady_state(W: float, W_bf: float, v: dict[str, float]) -> tuple[float, float]:
    """(T_p, T_r) at the throughflow W and the backflow W_bf: the closed form of the docstring."""
    c_p = v["kappa"] * v["c_v"]
    h_p, h_r = v["K_hp"] * W ** 0.75, v["K_hr"] * (W + W_bf) ** 0.75
    T_p = (c_p * W * v["T_a"] + h_p * v["T_wp"]) / (c_p * W + h_p)
    T_r = (c_p * W * T_p + c_p * W_bf * v["T_bf"] + h_r * v["T_wr"]) / (c_p * (W + W_bf) + h_r)
    return T_p, T_r


def tip_in_start(f_bf: float, **overrides: float) -> dict[str, float]:
    """The manifold's parameters with its start at the steady state before the tip-in: the throttle
    flow W_0 that holds P_0 and the temperatures, found by fixed point (W_0 = c P_0 / T_r)."""
    v = part_values(**overrides)
    T_r = v["T_r_start"]
    for _ in range(60):
        T_p, T_r = steady_state(C_PORT * P_0 / T_r, f_bf * C_PORT * P_0 / T_r, v)
    return {**overrides, "p_start": P_0, "T_p_start": T_p, "T_r_start": T_r, "W_0": C_PORT * P_0 / T_r}


def rig_text(manifold: dict[str, float], *, w_in: str, backflow: str | None = "0", port: str = "speed-density",
             t_end: float = 0.6, dt: float = 2e-5, output_dt: float = 1e-3, part: Path = PART) -> str:
    """The manifold between the throttle flow ``w_in`` (an expression of t) and either the
    speed-density port (W_n = c p / T at the part's `temperature`) or ``port`` as a constant flow;
    ``backflow`` None for a part without that input (intake_manifold_polytropic.yaml)."""
    overrides = ", ".join(f"{name}: {value!r}" for name, value in manifold.items())
    inputs = "inflow: w_in" + ("" if backflow is None else f', backflow: "{backflow}"')
    law = ("{type: R, flow: \"c*e/m.temperature\"}" if port == "speed-density"
           else f"{{type: Sf, flow: {port}}}")
    return f"""name: manifold_runners_rig
parameters: {{c: {C_PORT!r}}}
signals:
  w_in: "{w_in}"
submodels:
  m: {{file: {part}, parameters: {{{overrides}}}, signals: {{{inputs}}}}}
elements:
  throttle: {{type: Sf, flow: w_in}}
  port: {law}
bonds: [[throttle, m.inlet], [m.outlet, port]]
simulation: {{t_end: {t_end}, method: rk4, dt: {dt}, output_dt: {output_dt}}}
"""


def run(text: str):
    import powerbond

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "rig.yaml"
        path.write_text(text)
        return powerbond.load(path).simulate()


def tip_in(f_bf: float, **overrides: float):
    """The tip-in from the steady state at P_0, backflow f_bf W_n; the result and the start used."""
    start = tip_in_start(f_bf, **overrides)
    W_0 = start.pop("W_0")
    text = rig_text(start, w_in=f"{W_0!r} if t < {T_STEP} else {W_0 * STEP!r}",
                    backflow=f"{f_bf!r}*c*m.pressure/m.runner_temperature")
    return run(text), start


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="manifold_runners.png")
    args = parser.parse_args(argv)
    runs = {"no backflow": tip_in(0.0), f"backflow {F_BF:.0%} at 500 K": tip_in(F_BF)}
    for label, (result, start) in runs.items():
        t = np.asarray(result.t)
        T_p, T_r, p = (np.asarray(result[f"m.{n}"]) for n in ("plenum_temperature", "runner_temperature", "pressure"))
        print(f"{label}: before T_p = {start['T_p_start']:.2f} K, T_r = {start['T_r_start']:.2f} K; "
              f"at 0.6 s p = {p[-1] / 1e3:.2f} kPa, T_p = {T_p[-1]:.2f} K, T_r = {T_r[-1]:.2f} K; "
              f"peak T_p = {T_p.max():.2f} K at {(t[T_p.argmax()] - T_STEP) * 1e3:.0f} ms, "
              f"peak T_r = {T_r.max():.2f} K at {(t[T_r.argmax()] - T_STEP) * 1e3:.0f} ms after the tip-in")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, (top, bottom) = plt.subplots(2, 1, figsize=(6.5, 5.6), sharex=True)
    for (label, (result, _)), style in zip(runs.items(), ("-", "--")):
        t = (np.asarray(result.t) - T_STEP) * 1e3
        top.plot(t, np.asarray(result["m.pressure"]) / 1e3, "k" + style, label=label)
        bottom.plot(t, result["m.plenum_temperature"], "C0" + style, label=f"plenum, {label}")
        bottom.plot(t, result["m.runner_temperature"], "C3" + style, label=f"runners, {label}")
    top.set_ylabel("pressure [kPa]")
    top.set_title("three-state manifold (seed 003): a throttle tip-in, +75 % flow")
    top.legend(loc="lower right")
    bottom.set_xlabel("time after the tip-in [ms]")
    bottom.set_ylabel("temperature [K]")
    bottom.set_xlim(-50, 550)
    bottom.legend(loc="upper right", fontsize=8)
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

"""LQR active suspension on the half car (seed 001 §2.17), compared with the passive car over the bump.

    python examples/active_suspension.py [--plot active_suspension.png]

The actuators of examples/half_car_active.yaml apply a force in each strut. Around rest the model
is linearised exactly (inputs: the road velocities and the two actuator forces); the state
feedback u = −K x minimises

    ∫ ρ_a (z̈² + (L/2)² θ̈²) + q_travel (q_f² + q_r²) + r (u_f² + u_r²) dt

with z̈ the heave and θ̈ the pitch acceleration, L the wheelbase and q the suspension travels

(accelerations are outputs that depend on the forces, so they add to R and the cross term N;
powerbond.analysis.output_weights builds them). The fixed-suspension half car has no tyre
compliance, so seed 001's third weight, tyre deflection, has no state here. The gains go into the
model as parameters (``--set g_f1=…``); the closed loop is simulated by the same compiled model.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import powerbond
from powerbond.analysis import lqr, modes, output_weights

MODEL = Path(__file__).with_name("half_car_active.yaml")
STATES = ("spring_f.q", "spring_r.q", "body.p", "body_J.p")
WEIGHTS = {"acceleration": 1.0, "travel": 2.0e4, "force": 1.0e-7}


def design(model, weights=WEIGHTS) -> dict[str, float]:
    """The LQR gains as the model's parameters g_f1 … g_r4."""
    linear = model.linearize()
    values = model.parameter_values()
    actuators = ["act_f", "act_r"]
    wheelbase = values["a"] + values["b"]
    Q, R, N = output_weights(linear, inputs=actuators, weights={
        "body.e": weights["acceleration"] / values["m"] ** 2,
        "body_J.e": weights["acceleration"] * (wheelbase / 2) ** 2 / values["J"] ** 2})
    for name in ("spring_f.q", "spring_r.q"):
        i = linear.states.index(name)
        Q[i, i] += weights["travel"]
    R += weights["force"] * np.eye(2)
    K = lqr(linear, inputs=actuators, Q=Q, R=R, N=N)
    order = [linear.states.index(name) for name in STATES]
    return {f"g_{side}{j + 1}": float(K[row, order[j]]) for row, side in enumerate("fr") for j in range(4)}


def measures(result, values) -> dict[str, float]:
    heave = result["body.e"] / values["m"]
    pitch = result["body_J.e"] / values["J"]
    return {"rms heave acceleration [m/s²]": float(np.sqrt(np.mean(heave**2))),
            "rms pitch acceleration [rad/s²]": float(np.sqrt(np.mean(pitch**2))),
            "peak front travel [m]": float(np.max(np.abs(result["spring_f.q"]))),
            "peak rear travel [m]": float(np.max(np.abs(result["spring_r.q"]))),
            "peak actuator force [N]": float(max(np.max(np.abs(result["act_f.e"])), np.max(np.abs(result["act_r.e"]))))}


def compare(t_end: float = 10.0):
    """(passive result, active result, gains, their measures, closed-loop modes)."""
    model = powerbond.load(MODEL)
    gains = design(model)
    options = dict(method="rk4", dt=1e-3, output_dt=0.01)
    passive = model.simulate(t_end, **options)
    active = model.simulate(t_end, params=gains, **options)
    values = model.parameter_values(gains)
    return passive, active, gains, measures(passive, values), measures(active, values), \
        modes(model.linearize(params=gains))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", help="write a comparison figure (PNG)")
    args = parser.parse_args(argv)
    passive, active, gains, before, after, closed = compare()
    print("LQR gains: " + ", ".join(f"{k} = {v:.4g}" for k, v in gains.items()))
    print(f"{'':34} {'passive':>12} {'active':>12}")
    for key in before:
        print(f"{key:34} {before[key]:>12.4g} {after[key]:>12.4g}")
    print("closed-loop modes: " + "; ".join(f"{m.frequency_hz:.3g} Hz, ζ = {m.damping_ratio:.3f}" for m in closed))
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        figure, axes = plt.subplots(3, 1, sharex=True, figsize=(8, 7))
        for result, label in ((passive, "passive"), (active, "LQR active")):
            axes[0].plot(result.t, result["body.f"], label=label)
            axes[1].plot(result.t, result["body_J.f"], label=label)
            axes[2].plot(result.t, result["act_f.e"], label=label)
        for axis, name in zip(axes, ("heave velocity [m/s]", "pitch rate [rad/s]", "front actuator [N]")):
            axis.set_ylabel(name)
            axis.grid(alpha=0.3)
        axes[0].legend()
        axes[2].set_xlabel("t [s]")
        figure.tight_layout()
        figure.savefig(args.plot, dpi=110)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

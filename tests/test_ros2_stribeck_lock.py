"""ROS2 through a Stribeck brake's lock (docs/conventions.md §6 and §8): a flywheel J spinning at w0
against a brake whose capacity rises as the slip falls, T(w) = T_k (1 + k exp(-(w/w_s)^2)), so
J dw/dt = -T(w) until the slip reaches zero and the brake locks at

    t_lock = integral from 0 to w0 of J / T(w) dw        (scipy's quad here, not powerbond).

Near the lock the linearised flywheel has a growing mode, lambda = -T'(w)/J, up to
0.858 T_k k/(w_s J) = 858 1/s at w = w_s/sqrt(2), so W = I - gamma h J of a 1 ms step is negative
there (gamma h lambda = 1.46). A step on an old W crossed the lock; its step again on the Jacobian at
its start, forced to the first try's single piece, sped the flywheel up from 0.36 to 7.2 rad/s and
the lock came 29 ms late. The step again now takes the halvings its own split test finds."""

import numpy as np
import pytest
from scipy.integrate import quad

import powerbond
from powerbond.modelfile import loads_graph

J, W0, T_K, K_STR, W_STR = 0.1, 20.0, 50.0, 1.0, 0.5

STRIBECK_BRAKE = f"""
name: stribeck_brake
parameters: {{J: {J}, w0: {W0}, T_k: {T_K}, k_str: {K_STR}, w_str: {W_STR}}}
elements:
  hub: {{type: '1'}}
  flywheel: {{type: I, inertia: J, p0: J*w0}}
  brake: {{type: R, friction: "T_k*(1 + k_str*exp(-(flywheel.f/w_str)**2))"}}
bonds:
  - [hub, flywheel]
  - [hub, brake]
"""


def lock_time() -> float:
    return quad(lambda w: J / (T_K * (1 + K_STR * np.exp(-(w / W_STR) ** 2))), 0.0, W0, epsabs=1e-14, epsrel=1e-12)[0]


@pytest.mark.parametrize("dt, tolerance", [(0.01, 0.02), (0.001, 0.003)])
@pytest.mark.parametrize("backend", ["c", "python"])
def test_the_flywheel_locks_when_the_closed_form_says_and_never_speeds_up(dt, tolerance, backend):
    graph, _ = loads_graph(STRIBECK_BRAKE)
    result = powerbond.Model(graph).simulate(0.08, method="ros2", dt=dt, output_dt=0.01, backend=backend)
    (lock,) = result.event_times("brake.lock")
    assert lock == pytest.approx(lock_time(), rel=tolerance)       # 0.039464 s
    speed = np.asarray(result["flywheel.f"])
    assert np.all(np.diff(speed) <= 1e-12)                            # a brake only takes energy out
    assert np.all(np.abs(speed[np.asarray(result.t) > lock]) < 1e-9)

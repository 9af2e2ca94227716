"""The modes of the stick–slip elements at an operating point (docs/events.md, "Friction"), for
:meth:`Model.linearize <powerbond.simulation.model.Model.linearize>`.

A friction element is held where its slip is zero and the hold that keeps it so lies within its
capacity (backward < hold < forward, equations/friction.py), else it slips in the sign of its slip
(at rest: the way the hold pushes). An operating point taken from a run has a held clutch's slip
zero only to the lock's tolerance (1e-9, ``SLIP_ZERO``) and the integrator's drift while it is held
(up to 5e-9 rad/s seen on sedan-planetary's band and forward clutch after its 1-2 shift at ROS2
2 ms), so here "zero" is |f| <= :data:`HELD_SLIP` (1e-6 rad/s or m/s: a clutch that slips at an
operating point slips far faster, or it would lock). The holds depend on which others hold (two clutches of a gear share the torque), so the
modes are found together, as an active set: every element at rest is taken as held, and while a
hold lies outside its capacity the one furthest outside (relative to its capacity) is let slip the
way its hold pushes. The values are the compiled outputs ``NAME.f``, ``NAME.e`` and ``NAME.hold``:

    forward  = e with stuck = 0, direction = +1     backward = e with stuck = 0, direction = -1
    hold     = NAME.hold with the modes of the set    (the effort for d(slip)/dt = 0)
"""

from __future__ import annotations

import numpy as np

#: A slip at most this [rad/s or m/s] counts as zero at an operating point (module docstring).
HELD_SLIP = 1e-6


def friction_modes(system, p: np.ndarray, t: float, x: np.ndarray, frictions: dict[str, bool],
                   given: set[str]) -> dict[str, float]:
    """``NAME.stuck`` and ``NAME.direction`` of each friction element in ``frictions`` (name: whether
    it is a freewheel) at ``(t, x)``, found as the module says; ``p`` (the compiled parameter
    vector) holds the discrete values and ends with the modes found; an element whose
    ``NAME.stuck`` is in ``given`` keeps its mode. A freewheel slips only backward (direction -1)."""
    index = {name: k for k, name in enumerate(system.parameter_names)}
    outputs = {name: k for k, name in enumerate(system.output_names)}

    def read(name: str) -> float:
        return float(system.outputs(t, x, p)[outputs[name]])

    def set_mode(name: str, stuck: float, direction: float) -> None:
        p[index[f"{name}.stuck"]], p[index[f"{name}.direction"]] = stuck, direction

    free = [name for name in frictions if f"{name}.stuck" not in given]
    capacity, slip = {}, {}
    for name in free:
        slip[name] = read(f"{name}.f")
        set_mode(name, 0.0, 1.0)
        forward = read(f"{name}.e")
        set_mode(name, 0.0, -1.0)
        backward = read(f"{name}.e")
        capacity[name] = (None if frictions[name] else forward, backward)   # a freewheel: no forward capacity
        held = abs(slip[name]) <= HELD_SLIP
        set_mode(name, 1.0 if held else 0.0, -1.0 if frictions[name] or (slip[name] < 0 and not held) else 1.0)
    while True:
        worst, excess, way = None, 0.0, 0.0
        for name in free:
            if p[index[f"{name}.stuck"]] < 0.5:
                continue
            hold = read(f"{name}.hold")
            forward, backward = capacity[name]
            scale = max(abs(backward), abs(forward or 0.0), 1e-300)
            for beyond, pushes in (((hold - forward) if forward is not None else -np.inf, 1.0), (backward - hold, -1.0)):
                if beyond >= 0.0 and beyond / scale >= excess:
                    worst, excess, way = name, beyond / scale, pushes
        if worst is None:
            break
        set_mode(worst, 0.0, -1.0 if frictions[worst] else way)
    return {f"{name}.{variable}": p[index[f"{name}.{variable}"]] for name in free for variable in ("stuck", "direction")}

"""Frequency response, transfer functions, python-control objects and LQR from a linearised model.

For ``linear`` from :meth:`powerbond.Model.linearize` (x' = A x + B u, y = C x + D u; inputs are the
sources by name, outputs the one-port efforts and flows ``NAME.e`` / ``NAME.f``):

* ``frequency_response``: H(jω) = C_o (jωI − A)⁻¹ B_i + D_oi for one input i and output o, as
  magnitude [output unit per input unit] and phase [deg] at the given frequencies [Hz];
* ``to_control``: a ``control.StateSpace`` with the states', inputs' and outputs' names (python-control
  allows no '.' in a signal name: ``body.f`` becomes ``body_f``);
* ``transfer_function``: the ``control.TransferFunction`` from one input to one output;
* ``lqr``: the state feedback u = −K x minimising ∫ (xᵀQx + uᵀRu + 2xᵀNu) dt for chosen inputs
  (``control.lqr``: the continuous algebraic Riccati equation); ``output_weights`` builds Q, R, N
  from weights on outputs (a body acceleration, a suspension travel).
"""

from __future__ import annotations

import numpy as np

from powerbond.errors import ModelError, Problem


def _index(names, name: str, what: str) -> int:
    if name not in names:
        raise ModelError(Problem(f"no such {what} (the model's {what}s: {', '.join(names)})", f"{what} '{name}'"))
    return list(names).index(name)


def frequency_response(linear, input_name: str, output_name: str, frequencies_hz) -> tuple[np.ndarray, np.ndarray]:
    """(|H|, ∠H in degrees) of ``output_name`` over ``input_name`` at ``frequencies_hz``."""
    i = _index(linear.inputs, input_name, "input")
    o = _index(linear.outputs, output_name, "output")
    A, B, C, D = (np.asarray(m, dtype=float) for m in (linear.A, linear.B, linear.C, linear.D))
    n = A.shape[0]
    response = []
    for frequency in np.asarray(frequencies_hz, dtype=float):
        s = 2j * np.pi * frequency
        x = np.linalg.solve(s * np.eye(n) - A, B[:, i]) if n else np.zeros(0)
        response.append(C[o] @ x + D[o, i])
    response = np.array(response)
    return np.abs(response), np.degrees(np.unwrap(np.angle(response)))


def to_control(linear):
    """The linearised model as a ``control.StateSpace`` (names kept)."""
    import control

    def names(given):
        return [name.replace(".", "_") for name in given]

    return control.ss(linear.A, linear.B, linear.C, linear.D, states=names(linear.states),
                      inputs=names(linear.inputs), outputs=names(linear.outputs), name=None)


def transfer_function(linear, input_name: str, output_name: str):
    """The ``control.TransferFunction`` from ``input_name`` to ``output_name``."""
    import control

    i = _index(linear.inputs, input_name, "input")
    o = _index(linear.outputs, output_name, "output")
    A, B, C, D = (np.asarray(m, dtype=float) for m in (linear.A, linear.B, linear.C, linear.D))
    return control.ss2tf(control.ss(A, B[:, [i]], C[[o], :], D[[o]][:, [i]], inputs=[input_name.replace(".", "_")],
                                    outputs=[output_name.replace(".", "_")]))


def lqr(linear, *, inputs, Q, R, N=None) -> np.ndarray:
    """The gain K (one row per input in ``inputs``) of u = −K x minimising ∫ xᵀQx + uᵀRu + 2xᵀNu dt."""
    import control

    columns = [_index(linear.inputs, name, "input") for name in inputs]
    B = np.asarray(linear.B, dtype=float)[:, columns]
    Q, R = np.asarray(Q, dtype=float), np.atleast_2d(np.asarray(R, dtype=float))
    weights = ((Q + Q.T) / 2, (R + R.T) / 2)  # symmetric to the last bit, as the Riccati solver demands
    if N is not None:
        weights += (np.asarray(N, dtype=float),)
    K, _, _ = control.lqr(np.asarray(linear.A, dtype=float), B, *weights)
    return np.asarray(K)


def output_weights(linear, *, inputs, weights: dict[str, float]):
    """(Q, R, N) that put ``weights[name]`` on the square of each output ``name`` (y = C x + D u)
    among the chosen ``inputs``: Q = Σ w CᵀC, R = Σ w DᵀD, N = Σ w CᵀD — an acceleration, which
    depends on the actuator forces, adds to R and N."""
    columns = [_index(linear.inputs, name, "input") for name in inputs]
    n, m = len(linear.states), len(columns)
    Q, R, N = np.zeros((n, n)), np.zeros((m, m)), np.zeros((n, m))
    for name, weight in weights.items():
        o = _index(linear.outputs, name, "output")
        c = np.asarray(linear.C, dtype=float)[o:o + 1, :]
        d = np.asarray(linear.D, dtype=float)[o:o + 1, columns]
        Q += weight * c.T @ c
        R += weight * d.T @ d
        N += weight * c.T @ d
    return (Q + Q.T) / 2, (R + R.T) / 2, N

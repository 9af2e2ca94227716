"""Linear modes: the eigenvalues of A as natural frequencies, damping ratios and the states in them.

For an eigenvalue λ of the linearised model (``Model.linearize``), one mode per real eigenvalue or
complex-conjugate pair (the one with Im λ ≥ 0), sorted by |λ|:

    frequency_hz = |λ| / 2π,       damping_ratio = −Re λ / |λ|

(for a pair, the undamped natural frequency and the damping ratio of s² + 2ζω s + ω²; for a real
eigenvalue, the corner frequency and ±1). ``participation`` gives each state's participation
factor p_i = |w_i v_i| / Σ_j |w_j v_j| (v the right, w the left eigenvector: independent of the
states' units), largest first.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Mode:
    eigenvalue: complex
    frequency_hz: float
    damping_ratio: float
    participation: tuple[tuple[str, float], ...]

    def to_dict(self) -> dict:
        return {"eigenvalue": [self.eigenvalue.real, self.eigenvalue.imag], "frequency_hz": self.frequency_hz,
                "damping_ratio": self.damping_ratio,
                "participation": {name: share for name, share in self.participation}}


def modes(linear, *, tolerance: float = 1e-9) -> list[Mode]:
    """The modes of ``linear`` (a :class:`~powerbond.equations.linearize.LinearModel`)."""
    A = np.asarray(linear.A, dtype=float)
    if A.size == 0:
        return []
    values, vectors = np.linalg.eig(A)
    try:
        left = np.linalg.inv(vectors).T
    except np.linalg.LinAlgError:  # a defective A: fall back to the right eigenvectors alone
        left = np.ones_like(vectors)
    found = []
    for k, value in enumerate(values):
        scale = max(abs(value), 1.0)
        if value.imag < -tolerance * scale:
            continue  # the conjugate of a pair already taken
        value = complex(value.real, 0.0) if abs(value.imag) <= tolerance * scale else complex(value)
        magnitude = abs(value)
        weights = np.abs(vectors[:, k] * left[:, k])
        shares = weights / weights.sum() if weights.sum() > 0 else weights
        order = np.argsort(-shares, kind="stable")
        participation = tuple((linear.states[i], float(shares[i])) for i in order if shares[i] > 1e-6)
        damping = -value.real / magnitude if magnitude > 0 else 1.0
        found.append(Mode(value, magnitude / (2 * math.pi), float(damping), participation))
    return sorted(found, key=lambda mode: (abs(mode.eigenvalue), mode.eigenvalue.imag))

"""Analysis of a model's behaviour around an operating point: modes, frequency response, transfer
functions, python-control objects, LQR."""

from .linear import frequency_response, lqr, to_control, transfer_function
from .modes import Mode, modes

__all__ = ["Mode", "frequency_response", "lqr", "modes", "to_control", "transfer_function"]

"""Analysis of a model's behaviour around an operating point: modes, frequency response, transfer
functions, python-control objects, LQR."""

from .linear import frequency_response, lqr, output_weights, to_control, transfer_function
from .modes import Mode, modes

__all__ = ["Mode", "frequency_response", "lqr", "modes", "output_weights", "to_control", "transfer_function"]

"""Analysis of a model's behaviour around an operating point: linear modes."""

from .modes import Mode, modes

__all__ = ["Mode", "modes"]

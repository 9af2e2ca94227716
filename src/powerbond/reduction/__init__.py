"""Proper models by MORA (seed 000 §2.3): remove the least active elements, keep what matters."""

from .eliminate import remove_elements
from .mora import Reduction, plan_removal, reduce_model

__all__ = ["Reduction", "plan_removal", "reduce_model", "remove_elements"]

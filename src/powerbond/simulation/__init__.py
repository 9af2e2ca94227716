"""Simulation: the Model API, integration of compiled systems, results."""

"""Vehicles: the part library assembled into cars, drive cycles, and the vehicle command."""

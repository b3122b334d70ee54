"""Simulation: scenarios, the compiled closed loop, runs."""

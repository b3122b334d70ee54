"""The pipeline: every stage's disk side — stores, caches, batch and sweep orchestration.

The numerical packages (``model`` … ``evaluate``, ``actuator``) are pure: objects in, objects,
DataFrames and figures out. This package loads configs, calls them, and reads and writes the
results folder; the CLI is a thin layer over its keyword-only functions.
"""

"""Evaluation: metrics, tables, figures and the report (they read files, never rerun anything)."""

"""Closed-form theory and the chapters' particle models (composite cylinders,
equivalent systems)."""

"""Datasets (netCDF with units and long names) and the paper-vs-pipeline join."""

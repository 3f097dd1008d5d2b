"""Shared helpers of the project's scripts: run the packaged FMU, write results, plot, corridors."""

"""Benchmarks: ``python -m benchmarks [--quick] [--out FILE]`` prints a table and writes JSON."""

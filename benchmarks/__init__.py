"""Benchmarks: each compares against a baseline in the same run and writes
results/<name>.md/.json."""

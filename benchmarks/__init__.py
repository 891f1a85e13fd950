"""catkinpy's benchmarks: `python -m benchmarks [NAME ...]` (see results.py)."""

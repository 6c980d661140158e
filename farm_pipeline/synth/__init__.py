"""Synthetic farms with ground truth (tests, benchmarks, training)."""

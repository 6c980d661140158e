"""Paper sec. 8: fidelity metrics, structure metrics, ablations, the foliage-tool baseline."""

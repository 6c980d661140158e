"""Paper sec. 6: tree PLM (6.1), road PLM (6.2, Algorithm 1), ground / grass (6.3)."""

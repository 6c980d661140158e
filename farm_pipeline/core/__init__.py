"""Foundation: errors, geometry, tiles, region config, crop registry, seeding, caches. No algorithms."""

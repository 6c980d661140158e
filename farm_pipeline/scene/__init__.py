"""Scene assembly: terrain (RTIN), plant models, tile glb build, top-down render (sec. 8.1)."""

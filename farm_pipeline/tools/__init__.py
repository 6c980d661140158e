"""Command-line tools and process helpers: the viewer server, the forkserver preload."""

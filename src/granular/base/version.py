"""The package version (one place; ``granular.__version__`` re-exports it)."""

__version__ = "0.1.0"

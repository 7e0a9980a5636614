"""The command line, thin over the API: `bitangent plan | simulate | demo | experiment`."""

from .main import main

__all__ = ["main"]

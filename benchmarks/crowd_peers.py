"""The peers of benchmarks/crowds.py: ORCA (`pyrvo`) and social forces (`pysocialforce`).

Each is included only when its package imports; `UNAVAILABLE` says why one is missing.
Adapters are not written yet: see docs/crowds.md, "Not done".
"""

from __future__ import annotations

import importlib

PEERS: dict = {}
UNAVAILABLE: dict = {}

import logging

for module in ("pyrvo", "pysocialforce"):
    try:
        importlib.import_module(module)
        logging.getLogger().setLevel(logging.WARNING)  # pysocialforce turns on DEBUG
        UNAVAILABLE[module] = "installed, but its adapter is not written yet"
    except Exception as e:  # noqa: BLE001 - any failure to import is a reason to report
        UNAVAILABLE[module] = f"cannot import: {type(e).__name__}: {e}"

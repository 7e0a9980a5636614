"""Results out: a plan or a run as GeoJSON, CSV, or MCAP for Foxglove.

`export_plan(scenario, plan, path)` and `export_run(result, path)` write by the file's
extension; `export_path` checks a path (folder and format) before any work. Each format's
layout is in its module: `features` (GeoJSON), `tables` (CSV), `recording` (MCAP, which needs
the `maps` extra).
"""

from .paths import EXPORT_FORMATS, export_path, known_format, writable_path
from .records import Record, of_plan, of_run

__all__ = ["export_plan", "export_run", "export_path", "writable_path", "known_format",
           "EXPORT_FORMATS", "Record"]


def export_plan(scenario, plan, path) -> str:
    """Write a plan (a PlanResult on `scenario`) to `path` (.geojson, .csv, .mcap)."""
    return _write(of_plan(scenario, plan), path)


def export_run(result, path) -> str:
    """Write a run (a SimulationResult) to `path` (.geojson, .csv, .mcap)."""
    return _write(of_run(result), path)


def _write(record: Record, path) -> str:
    from .features import write_geojson
    from .recording import write_mcap
    from .tables import write_csv

    path = export_path(path)
    writers = {"geojson": write_geojson, "csv": write_csv, "mcap": write_mcap}
    writers[path.rsplit(".", 1)[1].lower()](record, path)
    return path

"""A results database's rows for analysis: runs and queries as lists of dicts, or as pandas
DataFrames when pandas is installed (Debian: python3-pandas). Read with the standard sqlite3
module, read-only; the schema is in docs/experiments.md ("Results database"). Paths are stored
as little-endian float64 x0 y0 x1 y1 ... and come back as (n, 2) numpy arrays."""

from __future__ import annotations

import os
import sqlite3
import urllib.parse
from typing import Any, Dict, List

import numpy as np


def _path(blob: bytes) -> np.ndarray:
    return np.frombuffer(blob or b"", dtype="<f8").astype(np.float64).reshape(-1, 2)


class Results:
    """A results database opened read-only: Results("results/x.sqlite").runs(), .queries(),
    .runs_frame(), .queries_frame(), .planners, .worlds, .budgets, .sessions, .config_json."""

    def __init__(self, db: str):
        if not os.path.exists(db):
            raise FileNotFoundError(f"results database '{db}': no such file")
        db = os.fspath(db)
        self.db = db
        # Read-only; immutable when no writer holds it open (no -wal file), so that reading
        # creates no -wal or -shm file beside it.
        live = os.path.exists(db + "-wal")
        uri = "file:" + urllib.parse.quote(os.path.abspath(db)) + ("?mode=ro" if live else "?mode=ro&immutable=1")
        self._conn = sqlite3.connect(uri, uri=True)
        self._conn.row_factory = sqlite3.Row
        try:
            exp = self._conn.execute("SELECT * FROM experiment").fetchone()
        except sqlite3.DatabaseError as e:
            raise ValueError(f"results database '{db}': not a replan results database ({e})") from None
        if exp is None:
            raise ValueError(f"results database '{db}': holds no experiment")
        self.name: str = exp["name"]
        self.config_json: str = exp["config_json"]
        self.config_hash: str = exp["config_hash"]
        self.master_seed: int = int(exp["master_seed"])
        self.planners: List[Dict[str, Any]] = [dict(r) for r in self._conn.execute("SELECT * FROM planners ORDER BY id")]
        for p in self.planners:
            p["params"] = {r["name"]: r["value"] for r in self._conn.execute(
                "SELECT name, value FROM planner_params WHERE planner_id = ? ORDER BY name", (p["id"],))}
        self.worlds: List[Dict[str, Any]] = [dict(r) for r in self._conn.execute(
            "SELECT id, label, source, world_seed, world_set, representative, runs, sensor_range, world_toml, "
            "optimal_cost_lower, optimal_cost_upper FROM worlds ORDER BY id")]
        for w in self.worlds:
            w["world_seed"] = int(w["world_seed"])
        self.budgets: List[float] = [r["seconds"] for r in self._conn.execute("SELECT seconds FROM budgets ORDER BY id")]
        self.sessions: List[Dict[str, Any]] = [dict(r) for r in self._conn.execute("SELECT * FROM sessions ORDER BY id")]

    def close(self) -> None:
        self._conn.close()

    def __enter__(self) -> "Results":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def runs(self, paths: bool = False) -> List[Dict[str, Any]]:
        """One dict per finished run: ids, planner/world labels, budget (s), seed, outcome, success,
        path_length, solution_time, queries, max_overrun, optimal costs; global_path with paths=True."""
        rows = []
        sql = ("SELECT r.*, p.label AS planner, w.label AS world, b.seconds AS budget FROM runs r "
               "JOIN planners p ON p.id = r.planner_id JOIN worlds w ON w.id = r.world_id "
               "JOIN budgets b ON b.id = r.budget_id ORDER BY r.id")
        for r in self._conn.execute(sql):
            d = dict(r)
            d["seed"] = int(d["seed"])
            d["success"] = bool(d["success"])
            blob = d.pop("global_path")
            if paths:
                d["global_path"] = _path(blob)
            rows.append(d)
        return rows

    def queries(self, paths: bool = False) -> List[Dict[str, Any]]:
        """One dict per query of every finished run: run_id, idx, start_x, start_y, robot_time,
        first_sensed_query, sensed_pieces, planning_time, overrun, status, iterations, planned_cost,
        followed_length, optimal costs; planned_path and followed_path with paths=True."""
        rows = []
        for r in self._conn.execute("SELECT * FROM queries ORDER BY run_id, idx"):
            d = dict(r)
            planned, followed = d.pop("planned_path"), d.pop("followed_path")
            if paths:
                d["planned_path"] = _path(planned)
                d["followed_path"] = _path(followed)
            rows.append(d)
        return rows

    def runs_frame(self, paths: bool = False):
        """runs() as a pandas DataFrame (ImportError naming python3-pandas when pandas is missing)."""
        return _frame(self.runs(paths))

    def queries_frame(self, paths: bool = False):
        """queries() as a pandas DataFrame."""
        return _frame(self.queries(paths))


def _frame(rows):
    try:
        import pandas as pd
    except ImportError:
        raise ImportError("replan.Results: DataFrames need pandas (Debian: apt-get install python3-pandas); "
                          "runs() and queries() return lists of dicts without it") from None
    return pd.DataFrame(rows)

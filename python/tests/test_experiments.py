"""Experiments: files, running into a database (progress, resuming), the rows as tables, the
statistics and the report."""

import math
import os
import sqlite3

import numpy as np
import pytest

import replan
from conftest import DATA

TINY = os.path.join(DATA, "experiment_tiny.toml")


def test_experiment_file():
    e = replan.Experiment.from_file(TINY)
    assert e.name == "tiny-pipeline"
    assert e.seed == 2 and e.runs == 4
    assert e.budgets == [0.5, 0.25]
    # 2 planners x 2 worlds x 2 budgets x 4 runs
    assert e.total_runs == 2 * 2 * 2 * 4
    assert "tiny-pipeline" in repr(e)
    d = e.to_dict()
    assert d["name"] == e.name and d["seed"] == e.seed and d["budgets"] == e.budgets
    assert [p["name"] for p in d["planners"]] == ["rrt-connect", "rrt-connect-smoothed"]
    assert all(p["params"]["max_iterations"] == 2000 for p in d["planners"])
    assert [w["world_seed"] for w in d["worlds"]] == [1, 2]
    assert isinstance(e.config, dict) and e.config["name"] == e.name
    assert isinstance(e.config_hash, str) and e.config_hash
    assert replan.Experiment.from_file(TINY).config_hash == e.config_hash


def test_experiment_from_toml(repo):
    text = ('name = "t"\nruns = 3\nbudgets = [0.01]\n[[planners]]\nname = "aorrtc"\n'
            '[[worlds]]\nworld = "wall-gap.toml"\n')
    e = replan.Experiment.from_toml(text, "inline", os.path.join(repo, "worlds"))
    assert e.name == "t" and e.total_runs == 3
    world = replan.World.from_toml(e.to_dict()["worlds"][0]["world_toml"])
    assert np.array_equal(world.rectangles, replan.World.builtin("wall-gap").rectangles)
    # The hash follows the content.
    other = replan.Experiment.from_toml(text.replace("runs = 3", "runs = 4"), "inline", os.path.join(repo, "worlds"))
    assert other.config_hash != e.config_hash


@pytest.mark.parametrize("file, words", [
    ("experiment_unknown_planner.toml", ["experiment_unknown_planner.toml", "line 5", "warp-drive"]),
    ("experiment_bad_param.toml", ["experiment_bad_param.toml", "planners[0].params.range"]),
    ("experiment_unknown_key.toml", ["experiment_unknown_key.toml", "'budget'"]),
    ("experiment_unknown_world.toml", ["experiment_unknown_world.toml", "moon"]),
    ("experiment_wrong_type.toml", ["experiment_wrong_type.toml", "'budgets'"]),
])
def test_bad_experiment_files(file, words):
    with pytest.raises(replan.Error) as e:
        replan.Experiment.from_file(os.path.join(DATA, file))
    for w in words:
        assert w in str(e.value)


def test_run_and_resume(tiny_db, tmp_path):
    r = tiny_db["result"]
    assert r["runs_total"] == 32 and r["runs_in_shard"] == 32
    assert r["already_done"] == 0 and r["ran"] == 32
    assert r["seconds"] >= 0
    # The callable got the progress lines, one call per line, no newlines.
    lines = tiny_db["lines"]
    assert lines and all(isinstance(s, str) and "\n" not in s for s in lines)
    assert any("32" in s for s in lines)
    again = replan.run_experiment(TINY, tiny_db["db"], progress=False)
    assert again["ran"] == 0 and again["already_done"] == 32


def test_run_experiment_object_and_shards(tmp_path):
    e = replan.Experiment.from_file(TINY)
    db = str(tmp_path / "sharded.sqlite")
    first = replan.run_experiment(e, db, shard="1/2", progress=False)
    assert first["runs_total"] == 32 and 0 < first["runs_in_shard"] < 32
    assert first["ran"] == first["runs_in_shard"]
    second = replan.run_experiment(e, db, shard="2/2", progress=False, jobs=2)
    assert first["runs_in_shard"] + second["runs_in_shard"] == 32
    assert len(replan.Results(db).runs()) == 32
    rest = replan.run_experiment(e, db, progress=False)
    assert rest["ran"] == 0


def test_progress_callable_exception_is_raised(tmp_path):
    def broken(line):
        raise RuntimeError("progress broke")
    with pytest.raises(RuntimeError, match="progress broke"):
        replan.run_experiment(TINY, str(tmp_path / "p.sqlite"), progress=broken)


def test_run_experiment_errors(tmp_path):
    db = str(tmp_path / "x.sqlite")
    with pytest.raises(ValueError, match="jobs"):
        replan.run_experiment(TINY, db, jobs=0)
    with pytest.raises(replan.Error, match="0/4"):
        replan.run_experiment(TINY, db, shard="0/4")
    with pytest.raises(replan.Error, match="no-such.toml"):
        replan.run_experiment(os.path.join(DATA, "no-such.toml"), db)


def test_results_rows(tiny_db):
    res = replan.Results(tiny_db["db"])
    runs = res.runs()
    assert len(runs) == tiny_db["result"]["runs_total"]
    assert {r["planner"] for r in runs} == {"RRT-Connect", "RRT-Connect (smoothed)"}
    assert {r["budget"] for r in runs} == {0.5, 0.25}
    assert [p["label"] for p in res.planners] == ["RRT-Connect", "RRT-Connect (smoothed)"]
    assert [w["label"] for w in res.worlds] == ["random-rectangles #1", "random-rectangles #2"]
    assert res.budgets == [0.5, 0.25]
    assert res.name == "tiny-pipeline"
    for r in runs:
        assert isinstance(r["success"], bool) and isinstance(r["seed"], int)
        assert "global_path" not in r
    with_paths = res.runs(paths=True)
    for r in with_paths:
        g = r["global_path"]
        assert g.dtype == np.float64 and g.ndim == 2 and g.shape[1] == 2
        if r["success"]:
            assert np.linalg.norm(np.diff(g, axis=0), axis=1).sum() == pytest.approx(r["path_length"], rel=1e-9)
    queries = res.queries()
    assert len(queries) == sum(r["queries"] for r in runs)
    q = res.queries(paths=True)[0]
    assert q["planned_path"].shape[1] == 2 and q["followed_path"].shape[1] == 2
    # The world a run was planned in reads back as a World.
    w = replan.World.from_toml(res.worlds[0]["world_toml"], "db")
    assert np.array_equal(w.rectangles, replan.World.builtin("random-rectangles", seed=1).rectangles)


def test_results_seeds_are_the_derived_seeds(tiny_db):
    """Run k of every cell uses derive_seed(master, k), so a run replays with simulate_run."""
    e = replan.Experiment.from_file(TINY)
    res = replan.Results(tiny_db["db"])
    runs = res.runs(paths=True)
    for r in runs:
        assert r["seed"] == replan.derive_seed(e.seed, r["run_index"])
    r = next(r for r in runs if r["planner"] == "RRT-Connect" and r["world"] == "random-rectangles #1")
    world = replan.World.builtin("random-rectangles", seed=1)
    again = replan.simulate_run(world, replan.Planner("rrt-connect", {"max_iterations": 2000}),
                                budget=r["budget"], seed=r["seed"])
    assert again.outcome == r["outcome"]
    assert np.array_equal(again.global_path, r["global_path"])


def test_results_frames(tiny_db):
    pd = pytest.importorskip("pandas")
    res = replan.Results(tiny_db["db"])
    df = res.runs_frame()
    assert isinstance(df, pd.DataFrame)
    assert len(df) == tiny_db["result"]["runs_total"]
    for col in ("planner", "world", "budget", "seed", "outcome", "success", "path_length", "queries"):
        assert col in df.columns
    qf = res.queries_frame()
    assert len(qf) == df["queries"].sum()
    for col in ("run_id", "idx", "status", "planning_time", "followed_length"):
        assert col in qf.columns
    table = df.groupby(["planner", "budget"])["success"].mean()
    assert len(table) == 4 and table.between(0, 1).all()


def test_results_bad_files(tmp_path):
    with pytest.raises(FileNotFoundError):
        replan.Results(str(tmp_path / "none.sqlite"))
    junk = tmp_path / "junk.sqlite"
    sqlite3.connect(str(junk)).execute("CREATE TABLE t (x)").connection.commit()
    with pytest.raises(ValueError):
        replan.Results(str(junk))
    with pytest.raises(replan.Error, match="none.sqlite"):
        replan.ResultsSummary(str(tmp_path / "none.sqlite"))


def test_results_summary(tiny_db):
    s = replan.ResultsSummary(tiny_db["db"])
    assert s.name == "tiny-pipeline"
    assert s.planners == ["RRT-Connect", "RRT-Connect (smoothed)"]
    assert s.worlds == ["random-rectangles #1", "random-rectangles #2"]
    assert s.budgets == [0.5, 0.25]
    assert s.expected_runs == s.finished_runs == 32
    assert isinstance(s.config, dict) and s.config_hash == replan.Experiment.from_file(TINY).config_hash
    assert isinstance(s.world(0), replan.World)
    assert np.array_equal(s.world("random-rectangles #2").rectangles,
                          replan.World.builtin("random-rectangles", seed=2).rectangles)
    runs = replan.Results(tiny_db["db"]).runs()
    for pi, planner in enumerate(s.planners):
        for wi, world in enumerate(s.worlds):
            for budget in s.budgets:
                c = s.cell(planner, world, budget)
                mine = [r for r in runs if r["planner"] == planner and r["world"] == world and r["budget"] == budget]
                assert c["runs"] == len(mine) == 4
                assert c["successes"] == sum(r["success"] for r in mine)
                assert c["success_rate"] == pytest.approx(c["successes"] / c["runs"])
                lo, hi = c["success_ci"]
                assert 0 <= lo <= c["success_rate"] <= hi <= 1
                assert c["path_length"]["n"] == 4
                lengths = sorted(r["path_length"] if r["success"] else math.inf for r in mine)
                assert lengths[1] <= c["path_length"]["median"] <= lengths[2]
                assert c["success_curve"].dtype == np.float64
                # Labels, indices and the budget's index give the same cell.
                same = s.cell(pi, wi, s.budgets.index(budget))
                assert same["successes"] == c["successes"] and same["path_length"] == c["path_length"]


def test_results_summary_bad_keys(tiny_db):
    s = replan.ResultsSummary(tiny_db["db"])
    with pytest.raises(ValueError, match="planner") as e:
        s.cell("warp-drive", 0, 0)
    assert "RRT-Connect" in str(e.value)  # the known labels
    with pytest.raises(ValueError, match="world"):
        s.cell(0, 5, 0)
    with pytest.raises(ValueError, match="budget"):
        s.cell(0, 0, 0.125)


def test_write_report_without_figures(tiny_db, tmp_path):
    out = tmp_path / "report"
    r = replan.write_report(tiny_db["db"], str(out), figures=False)
    report_md = r["report_md"]
    assert os.path.isfile(report_md)
    assert os.path.samefile(os.path.dirname(report_md), out)
    text = open(report_md).read()
    assert "tiny-pipeline" in text
    assert r["figures_problem"]  # says why there are no figures
    for f in r["files"]:
        assert os.path.isfile(os.path.join(out, f)), f
    assert any(f.endswith(".tex") for f in r["files"])


def test_write_report_bad_format(tiny_db, tmp_path):
    with pytest.raises(ValueError, match="gif"):
        replan.write_report(tiny_db["db"], str(tmp_path / "r"), formats=("gif",))


def test_write_report_with_figures(tiny_db, tmp_path):
    if not os.path.exists("/usr/bin/python3"):
        pytest.skip("the figures are drawn by Debian's /usr/bin/python3")
    out = tmp_path / "figs"
    lines = []
    r = replan.write_report(tiny_db["db"], str(out), figures=True, progress=lines.append)
    assert r["figures_problem"] == ""
    pngs = [f for f in r["files"] if f.endswith(".png")]
    assert pngs
    for f in pngs:
        with open(os.path.join(out, f), "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"
    assert any(line.startswith("figure ") for line in lines)


def test_run_experiment_with_the_oracle(tmp_path):
    db = str(tmp_path / "oracle.sqlite")
    replan.run_experiment(TINY, db, progress=False, oracle=True)
    res = replan.Results(db)
    for w, seed in zip(res.worlds, (1, 2)):
        opt = replan.optimal_world_cost(replan.World.builtin("random-rectangles", seed=seed))
        assert w["optimal_cost_lower"] == pytest.approx(opt.lower, rel=1e-9)
        assert w["optimal_cost_lower"] <= w["optimal_cost_upper"]
    for r in res.runs():
        assert r["optimal_cost_lower"] is not None
        if r["success"]:
            assert r["path_length"] >= r["optimal_cost_lower"] * (1 - 1e-9)
    for q in res.queries():
        assert q["optimal_cost_lower"] is not None
        if q["status"] == "solved":
            # No planner beats the exact optimum of the view it planned in.
            assert q["planned_cost"] >= q["optimal_cost_lower"] * (1 - 1e-9)
    cell = replan.ResultsSummary(db).cell(0, 0, 0)
    assert cell["suboptimality"] is not None and cell["suboptimality"]["median"] >= 1 - 1e-9
    assert cell["query_suboptimality"] is not None
    # The oracle is off again for the next call.
    plain = str(tmp_path / "plain.sqlite")
    replan.run_experiment(TINY, plain, progress=False)
    assert all(r["optimal_cost_lower"] is None for r in replan.Results(plain).runs())
    assert replan.ResultsSummary(plain).cell(0, 0, 0)["suboptimality"] is None


def test_results_metadata(tiny_db):
    e = replan.Experiment.from_file(TINY)
    with replan.Results(tiny_db["db"]) as res:
        assert res.master_seed == e.seed
        assert res.config_hash == e.config_hash
        assert isinstance(res.config_json, str) and '"tiny-pipeline"' in res.config_json
        assert len(res.sessions) >= 1
        assert res.planners[0]["params"]["max_iterations"] == 2000
        n = len(res.runs())
    assert n == 32
    with pytest.raises(sqlite3.ProgrammingError):
        res.runs()  # closed


def test_results_summary_numpy_keys(tiny_db):
    """Indices and budgets often come out of numpy or pandas (np.int64, np.float32)."""
    s = replan.ResultsSummary(tiny_db["db"])
    ref = s.cell(1, 1, 0)
    assert s.cell(s.planners[1], s.worlds[1], "500 ms")["successes"] == ref["successes"]
    assert s.cell(1, 1, np.float64(0.5))["path_length"] == ref["path_length"]
    assert s.cell(np.int64(1), np.int64(1), np.int64(0))["path_length"] == ref["path_length"]
    assert s.cell(1, 1, np.float32(0.5))["path_length"] == ref["path_length"]


def test_paths_may_be_pathlib(tmp_path, repo):
    """Every file argument takes an os.PathLike, as replan.Results (and open()) do."""
    import pathlib

    e = replan.Experiment.from_file(pathlib.Path(TINY))
    assert e.name == "tiny-pipeline"
    db = tmp_path / "pathlib.sqlite"
    assert replan.run_experiment(pathlib.Path(TINY), db, progress=False)["ran"] == 32
    assert replan.ResultsSummary(db).finished_runs == 32
    assert len(replan.Results(db).runs()) == 32
    assert os.path.isfile(replan.write_report(db, tmp_path / "report", figures=False)["report_md"])
    assert replan.World.from_file(pathlib.Path(repo) / "worlds" / "wall-gap.toml").name == "wall-gap"

"""replan.plotting: figures of worlds, runs and success against budget, drawn with Agg."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import replan  # noqa: E402
import replan.plotting as rp  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def run(random_world):
    return replan.simulate_run(random_world, replan.Planner("aorrtc", {"max_iterations": 300}), budget=10.0, seed=1)


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == PNG


def test_plot_world(wall_gap, tmp_path):
    fig, ax = rp.plot_world(wall_gap)
    try:
        assert len(ax.patches) == 1 + len(wall_gap.rectangles)  # the bounds and each rectangle
        assert ax.get_xlim() == tuple(wall_gap.bounds[:, 0])
        fig.savefig(tmp_path / "world.png")
        assert is_png(tmp_path / "world.png")
    finally:
        plt.close(fig)


def test_plot_run(random_world, run, tmp_path):
    fig, ax = rp.plot_run(random_world, run)
    try:
        assert isinstance(fig, matplotlib.figure.Figure)
        assert ax.figure is fig
        assert run.outcome in ax.get_title()
        # The followed path is drawn, point for point.
        drawn = [line for line in ax.get_lines() if line.get_label() == "followed"]
        assert len(drawn) == 1
        assert np.array_equal(np.column_stack(drawn[0].get_data()), run.global_path)
        out = tmp_path / "run.png"
        fig.savefig(out, dpi=60)
        assert out.stat().st_size > 1000 and is_png(out)
    finally:
        plt.close(fig)


def test_plot_one_query_on_given_axes(random_world, run, tmp_path):
    fig, axes = plt.subplots(1, 2)
    try:
        f1, a1 = rp.plot_run(random_world, run, ax=axes[0], query=0)
        f2, a2 = rp.plot_run(random_world, run, ax=axes[1], query=run.queries - 1, title="last")
        assert f1 is fig and f2 is fig and a1 is axes[0] and a2 is axes[1]
        assert a2.get_title() == "last"
        fig.savefig(tmp_path / "two.png", dpi=50)
        assert is_png(tmp_path / "two.png")
        with pytest.raises(ValueError, match="query"):
            rp.plot_run(random_world, run, ax=axes[0], query=run.queries)
    finally:
        plt.close(fig)


def test_plot_success_against_budget(tmp_path):
    rows = [
        {"planner": "a", "budget": 0.01, "success_rate": 0.5, "success_ci": (0.2, 0.8)},
        {"planner": "a", "budget": 0.001, "success_rate": 0.25, "success_ci": (0.05, 0.6)},
        {"planner": "b", "budget": 0.001, "success_rate": 1.0, "success_ci": (0.7, 1.0)},
    ]
    fig, ax = rp.plot_success_against_budget(rows)
    try:
        lines = {line.get_label(): line for line in ax.get_lines()}
        assert set(lines) == {"a", "b"}
        x, y = lines["a"].get_data()
        assert list(x) == [0.001, 0.01] and list(y) == [0.25, 0.5]  # sorted by budget
        assert ax.get_xscale() == "log"
        fig.savefig(tmp_path / "success.png", dpi=50)
        assert is_png(tmp_path / "success.png")
    finally:
        plt.close(fig)

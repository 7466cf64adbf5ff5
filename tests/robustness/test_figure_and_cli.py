"""The shard command (python -m replicate.robustness) and the figure, on a tiny sweep."""
import json

import pytest

from replicate.cli import ROOT
from replicate.robustness.results import montecarlo as mc
from replicate.robustness.__main__ import main as shard_main


def _config(tmp_path, **opts):
    import yaml

    cfg = yaml.safe_load((ROOT / "workflow" / "config.yaml").read_text())
    cfg["options"] = {"robustness/montecarlo": opts}
    path = tmp_path / "config.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def test_shard_command_writes_columns_and_provenance(tmp_path, capsys, monkeypatch, tree, local_controllers):
    monkeypatch.setenv("SLURM_JOB_ID", "12345")
    out = tmp_path / "1_of_2.json"
    assert shard_main(["shard", "1", "2", "--out", str(out), "--results", str(tree / "results"), "--config",
                       str(_config(tmp_path, n_samples=3, controllers=local_controllers))]) == 0
    doc = json.loads(out.read_text())
    assert doc["shard"] == 1 and doc["n_shards"] == 2 and doc["provenance"]["slurm_job_id"] == "12345"
    # samples -1 (nominal), 0, 1, 2; shard 1 of 2 takes i with (i + 1) mod 2 = 1, for every controller
    assert doc["samples"] == [0, 2] and sorted(doc["controllers"]) == sorted(local_controllers)
    assert all(len(d["alpha"]) == 2 for d in doc["controllers"].values())
    assert "SLURM_JOB_ID=12345" in capsys.readouterr().err


def test_shard_command_bad_input_is_one_line(tmp_path, capsys):
    cfg = _config(tmp_path, n_samples=3)
    assert shard_main(["shard", "2", "2", "--out", str(tmp_path / "x.json"), "--config", str(cfg)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("replicate: error:") and "0 <= k < K" in err[-1]


@pytest.fixture(scope="module")
def saved(tmp_path_factory, tree, all_controllers):
    """summary.json and samples.mcap of a 40-sample sweep of every controller."""
    from replicate.io.mcaplog import write_series
    from replicate.io.tables import jsonable, write_json

    res = mc.compute({"n_samples": 40, "controllers": all_controllers}, tree / "data" / "robustness")
    out = tmp_path_factory.mktemp("fig") / "robustness" / "montecarlo"
    write_json(out / "summary.json", {"paper": "robustness", "result": "montecarlo", "status": "ok", "message": "",
                                      "values": jsonable(res.values), "units": res.units,
                                      "provenance": res.provenance})
    write_series(out / "samples.mcap", res.series[0], {})
    return out


def test_figure_from_saved_results(tmp_path, saved):
    from replicate.robustness.figures import montecarlo as fig

    png, pdf = tmp_path / "m.png", tmp_path / "m.pdf"
    fig.plot(saved.parent, png, pdf)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and pdf.read_bytes()[:5] == b"%PDF-"
    first = png.read_bytes()
    fig.plot(saved.parent, png, pdf)
    assert png.read_bytes() == first  # byte-deterministic


def test_figure_layout_legend_inside_no_overlaps(saved):
    """Grouped by paper (a row per plant under its title, every controller labelled once), the
    legend inside the figure, and no two panels (axes with their ticks and labels) or row
    titles overlapping."""
    from replicate.io.mcaplog import read_log
    from replicate.io.tables import read_summary
    from replicate.robustness.figures import montecarlo as fig

    summary = read_summary(saved / "summary.json")
    f = fig.draw(summary, read_log(saved / "samples.mcap", metadata=False))
    f.canvas.draw()
    r = f.canvas.get_renderer()
    W, H = f.bbox.width, f.bbox.height
    axes = f.get_axes()
    plants = list(dict.fromkeys(summary["provenance"]["groups"].values()))
    assert len(axes) == 3 * len(plants) == 12
    labels = [t.get_text() for ax in axes[::3] for t in ax.get_yticklabels()]
    assert labels == [summary["provenance"]["labels"][c] for c in summary["values"]["controllers"]]
    boxes = [ax.get_tightbbox(r) for ax in axes] + [sf._suptitle.get_window_extent(r) for sf in f.subfigs]
    for i in range(len(boxes)):
        b = boxes[i]
        assert b.x0 >= 0 and b.y0 >= 0 and b.x1 <= W and b.y1 <= H, f"panel or title {i} leaves the figure"
        for j in range(i + 1, len(boxes)):
            assert not b.overlaps(boxes[j]), f"panels or titles {i} and {j} overlap"
    (leg,) = f.legends
    lb = leg.get_window_extent(r)
    assert lb.x0 >= 0 and lb.y0 >= 0 and lb.x1 <= W and lb.y1 <= H, "legend outside the figure"
    assert not any(lb.overlaps(b) for b in boxes), "legend over a panel"
    import matplotlib.pyplot as plt

    plt.close(f)


def test_figure_imports_no_solver():
    import ast
    import inspect

    from replicate.robustness.figures import montecarlo as fig

    tree = ast.parse(inspect.getsource(fig))
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    names = {a.name for n in top for a in n.names} | {getattr(n, "module", "") or "" for n in top}
    assert not any(x.startswith(("control", "cvxpy", "scipy", "matplotlib")) for x in names)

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


def test_shard_command_writes_rows_and_provenance(tmp_path, capsys, monkeypatch, local_controllers):
    monkeypatch.setenv("SLURM_JOB_ID", "12345")
    out = tmp_path / "1_of_2.json"
    assert shard_main(["shard", "1", "2", "--out", str(out), "--config",
                       str(_config(tmp_path, n_samples=3, controllers=local_controllers))]) == 0
    doc = json.loads(out.read_text())
    assert doc["shard"] == 1 and doc["n_shards"] == 2 and doc["provenance"]["slurm_job_id"] == "12345"
    # items per controller: nominal (-1), 0, 1, 2; shard 1 of 2 takes every second item
    n_ctrl = len({r["c"] for r in doc["rows"]})
    assert n_ctrl >= 4 and [(r["c"], r["i"]) for r in doc["rows"]] == [(c, i) for c in range(n_ctrl) for i in (0, 2)]
    assert "SLURM_JOB_ID=12345" in capsys.readouterr().err


def test_shard_command_bad_input_is_one_line(tmp_path, capsys):
    cfg = _config(tmp_path, n_samples=3)
    assert shard_main(["shard", "2", "2", "--out", str(tmp_path / "x.json"), "--config", str(cfg)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].startswith("replicate: error:") and "0 <= k < K" in err[-1]


def test_figure_from_saved_results(tmp_path, root, local_controllers):
    from replicate.io.mcaplog import write_series
    from replicate.io.tables import write_json
    from replicate.robustness.figures import montecarlo as fig

    res = mc.compute({"n_samples": 4, "controllers": local_controllers}, root / "data" / "robustness")
    out = tmp_path / "robustness" / "montecarlo"
    write_json(out / "summary.json", {"paper": "robustness", "result": "montecarlo", "status": "ok", "message": "",
                                      "values": res.values, "units": res.units, "provenance": res.provenance})
    write_series(out / "samples.mcap", res.series[0], {})
    png, pdf = tmp_path / "m.png", tmp_path / "m.pdf"
    fig.plot(tmp_path / "robustness", png, pdf)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and pdf.read_bytes()[:5] == b"%PDF-"
    first = png.read_bytes()
    fig.plot(tmp_path / "robustness", png, pdf)
    assert png.read_bytes() == first  # byte-deterministic


def test_figure_imports_no_solver():
    import ast
    import inspect

    from replicate.robustness.figures import montecarlo as fig

    tree = ast.parse(inspect.getsource(fig))
    top = [n for n in tree.body if isinstance(n, (ast.Import, ast.ImportFrom))]
    names = {a.name for n in top for a in n.names} | {getattr(n, "module", "") or "" for n in top}
    assert not any(x.startswith(("control", "cvxpy", "scipy", "matplotlib")) for x in names)

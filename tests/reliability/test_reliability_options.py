"""Issue 14, item 2: Snakemake's own overrides reach the computation.

``--configfile`` overlays and ``--config`` change the rule's params; the job must compute with
exactly those options (passed as ``--options JSON``, never re-read from workflow/config.yaml)
and record them in ``provenance.options`` (the result's own options only)."""
import json

import pytest
import yaml

from reliability_support import run_snakemake, small_tree

pytestmark = pytest.mark.slow

FIG4 = "results/damaren2000/fig4/summary.json"


def _prov(tree):
    return json.loads((tree / FIG4).read_text())["provenance"]


def test_configfile_overlay_reaches_the_job(tmp_path):
    tree = small_tree(tmp_path / "t")  # workflow/config.yaml: fig4 with periods 2
    r = run_snakemake(tree, FIG4)
    assert r.returncode == 0, r.stderr[-2000:]
    assert _prov(tree)["options"] == {"periods": 2}
    base = (tree / "results/damaren2000/fig4/pd.mcap").stat().st_size
    other = tree / "other.yaml"
    other.write_text(yaml.safe_dump({"options": {"damaren2000/fig4": {"periods": 3}}}))
    r = run_snakemake(tree, FIG4, "--configfile", "workflow/config.yaml", "other.yaml")
    assert r.returncode == 0, r.stderr[-2000:]
    assert _prov(tree)["options"] == {"periods": 3}  # the overlay, not workflow/config.yaml
    assert (tree / "results/damaren2000/fig4/pd.mcap").stat().st_size > base  # a longer simulation


def test_typed_config_value_is_accepted_and_reaches_the_job(tmp_path):
    tree = small_tree(tmp_path / "t")
    r = run_snakemake(tree, FIG4, "--config", 'options={"damaren2000/fig4": {"periods": 3}}')
    assert r.returncode == 0, r.stderr[-2000:]
    assert _prov(tree)["options"] == {"periods": 3}
    # a string that is not a number is still refused, naming the key
    r = run_snakemake(tree, FIG4, "-n", "--config", 'options={"damaren2000/fig4": {"periods": two}}')
    assert r.returncode != 0
    assert "options.damaren2000/fig4.periods" in r.stderr

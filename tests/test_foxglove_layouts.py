"""The Foxglove layouts shipped with the logs (issue 32): ``workflow/foxglove/<paper>.json``, one
per paper, in Foxglove's layout format (``configById`` of panels keyed ``<Type>!<id>``, a
mosaic ``layout`` tree, Tab panels with their own trees, Plot panels whose ``paths`` are
message paths ``/topic.field`` or ``/topic.field[k]``). Each layout parses, every panel it names
exists and every panel is placed, and every topic and field it plots exists in the built logs of
that paper: the topic in some ``results/<paper>/**/*.mcap``, the field in that topic's schema
(an index only on an array field, within its width)."""
import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYOUTS = ROOT / "workflow" / "foxglove"
PAPERS = ("damaren2000", "forbes2011", "forbes2012")
#: a Plot path: /topic (segments of [A-Za-z0-9_]) . field [index]
PATH = re.compile(r"(?P<topic>(?:/[A-Za-z0-9_]+)+)\.(?P<field>[A-Za-z_][A-Za-z0-9_]*)(?:\[(?P<index>\d+)\])?")


def _layout(paper):
    return json.loads((LAYOUTS / f"{paper}.json").read_text())


def _placed(node) -> list:
    """Panel ids of a mosaic tree (a panel id, or ``{direction, first, second}``)."""
    if isinstance(node, str):
        return [node]
    assert set(node) <= {"direction", "first", "second", "splitPercentage"}, node
    assert node["direction"] in ("row", "column"), node
    return _placed(node["first"]) + _placed(node["second"])


def _plots(doc) -> dict:
    return {pid: cfg for pid, cfg in doc["configById"].items() if pid.startswith("Plot!")}


def test_one_layout_per_paper_and_no_other():
    assert sorted(p.stem for p in LAYOUTS.glob("*.json")) == sorted(PAPERS)


@pytest.mark.parametrize("paper", PAPERS)
def test_layout_parses_and_every_panel_is_placed(paper):
    doc = _layout(paper)
    assert set(doc) >= {"configById", "layout", "globalVariables", "userNodes", "playbackConfig"}
    config = doc["configById"]
    placed = _placed(doc["layout"])
    for pid in list(placed):
        assert pid in config, (paper, pid)
        if pid.startswith("Tab!"):
            tabs = config[pid]["tabs"]
            assert tabs and 0 <= config[pid]["activeTabIdx"] < len(tabs)
            for tab in tabs:
                assert tab["title"]
                placed += _placed(tab["layout"])
    assert sorted(placed) == sorted(config), (paper, "panels placed twice or never")
    assert all(pid.split("!", 1)[0] in ("Tab", "Plot") and pid.split("!", 1)[1] for pid in config)
    plots = _plots(doc)
    assert plots
    for pid, cfg in plots.items():
        assert cfg["xAxisVal"] == "timestamp" and cfg["foxglovePanelTitle"], pid
        assert cfg["paths"], pid
        for path in cfg["paths"]:
            assert PATH.fullmatch(path["value"]), (pid, path["value"])
            assert path["enabled"] is True and path["timestampMethod"] == "receiveTime" and path["label"]


def _schemas(paper) -> dict:
    """``{topic: {field: (schema property, width or None)}}`` over the built logs of ``paper``."""
    from mcap.reader import make_reader

    from replicate.io.mcaplog import read_log

    files = sorted((ROOT / "results" / paper).rglob("*.mcap"))
    if not files:
        pytest.skip(f"no results/{paper} logs (run the DAG first)")
    out = {}
    for f in files:
        with open(f, "rb") as fh:
            summary = make_reader(fh).get_summary()
        log = read_log(f, metadata=False)
        for ch in summary.channels.values():
            props = json.loads(summary.schemas[ch.schema_id].data)["properties"]
            cols = log.channels.get(ch.topic, {})
            fields = out.setdefault(ch.topic, {})
            for k, prop in props.items():
                width = cols[k].shape[1] if k in cols and cols[k].ndim == 2 else None
                old = fields.get(k, (prop, width))[1]
                fields[k] = (prop, width if old is None else min(old, width or old))
    return out


@pytest.mark.parametrize("paper", PAPERS)
def test_every_plotted_topic_and_field_exists_in_the_built_logs(paper):
    schemas = _schemas(paper)
    missing = []
    for pid, cfg in _plots(_layout(paper)).items():
        for path in cfg["paths"]:
            m = PATH.fullmatch(path["value"])
            fields = schemas.get(m["topic"])
            if fields is None:
                missing.append(f"{pid}: topic {m['topic']} is in no results/{paper} log")
                continue
            if m["field"] not in fields:
                missing.append(f"{pid}: {m['topic']} has no field {m['field']} (has {sorted(fields)})")
                continue
            prop, width = fields[m["field"]]
            if m["index"] is not None:
                if prop["type"] != "array" or width is None or int(m["index"]) >= width:
                    missing.append(f"{pid}: {path['value']}: not an element of an array field (width {width})")
            elif prop["type"] == "array":
                missing.append(f"{pid}: {path['value']} is an array field: plot one element, [k]")
    assert not missing, missing


def test_the_path_rule_reads_the_topic_rule():
    """A layout path splits at the first dot: the reason topics have none (mcaplog.topic_name)."""
    from replicate.io.mcaplog import topic_name

    m = PATH.fullmatch(f"{topic_name('n5_tip_mass_x1.5')}.rho")
    assert (m["topic"], m["field"]) == ("/n5_tip_mass_x1p5", "rho")
    assert PATH.fullmatch("/n5_tip_mass_x1.5.rho") is None


import pytest
import yaml

from replicate.forbes2011.twolink import params
from replicate.params import ParameterError

from pathlib import Path

DATA = Path(__file__).resolve().parents[3] / "data" / "forbes2011"


def _write(tmp_path, mutate):
    doc = yaml.safe_load((DATA / "twolink.yaml").read_text())
    mutate(doc)
    (tmp_path / "twolink.yaml").write_text(yaml.safe_dump(doc))
    return tmp_path


def test_loads(TP):
    assert TP.table3.EI == pytest.approx(70e9 * 5.2083e-10, rel=1e-12)
    assert TP.choices.n_modes == (2, 2)
    assert len(TP.table4) == 5 and TP.table4[4]["h"][4] == 31.1785


@pytest.mark.parametrize("mutate, words", [
    (lambda d: d["table3"]["J_tip2"].update(value=-1e-3), "'J_tip2' must be non-negative"),
    (lambda d: d["manoeuvre"]["theta_b_deg"].update(value=[-15.0, 185.0]), "outside the workspace"),
    (lambda d: d["manoeuvre"]["theta_b_deg"].update(value=[-15.0]), "two finite angles"),
    (lambda d: d["choices"]["n_modes"].update(value=[2, 0]), "n_modes"),
    (lambda d: d["choices"]["horizon"].update(value=1.0), "shorter than the slew"),
    (lambda d: d["weights"]["r"].update(value=0.0), "'r' must be positive"),
    (lambda d: d["table4"]["rows"][1].update(h=[1.0]), "table4.rows[1].h"),
    (lambda d: d["choices"]["spr_grid"].update(hi=1e-3), "spr_grid"),
    (lambda d: d.update(extra=1), "unknown key 'extra'"),
])
def test_bad_input_one_line(tmp_path, mutate, words):
    d = _write(tmp_path, mutate)
    with pytest.raises(ParameterError) as exc:
        params.validate(d)
    msg = str(exc.value)
    assert words in msg and "\n" not in msg and "twolink.yaml" in msg


def test_negative_payload_scale(TP):
    with pytest.raises(ParameterError, match="payload scale"):
        TP.arm(payload_scale=-1.0)


def test_missing_file(tmp_path):
    with pytest.raises(ParameterError, match="no such file"):
        params.validate(tmp_path)

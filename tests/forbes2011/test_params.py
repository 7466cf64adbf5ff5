import shutil

import pytest

from replicate.forbes2011.params import load, validate
from replicate.params import ParameterError

DATA = __import__("pathlib").Path(__file__).resolve().parents[2] / "data" / "forbes2011"


def test_loads_table1(P):
    assert P.link.L == 1.0 and P.link.m_tip == 1.5
    assert P.link.EI == pytest.approx(3.5, rel=1e-12)
    assert [r.n for r in P.table2] == [1, 2, 3, 4, 5]
    assert P.disc.n_elastic == 2


def _write(tmp_path, old, new):
    shutil.copy(DATA / "parameters.yaml", tmp_path / "parameters.yaml")
    p = tmp_path / "parameters.yaml"
    text = p.read_text()
    assert old in text
    p.write_text(text.replace(old, new, 1))
    return tmp_path


@pytest.mark.parametrize("old,new,match", [
    ("m_tip: {value: 1.5", "m_tip: {value: -1.5", "m_tip"),
    ("I: {value: 5.0e-11", "I: {value: 6.0e-11", "h w"),
    ("n_elastic:\n    value: 2", "n_elastic:\n    value: 0", "n_elastic"),
    ("value: clamped_tip_mass", "value: pinned", "basis"),
    ("c_p: 3.5754", "c_p: 0.0", "c_p"),
    ("sigma_3: 0.72370", "sigma_3: -1.0", "sigma_3"),
    ("full_order_start:\n  value: [4.493", "full_order_start:\n  value: [44.93", "full_order_start"),
    ("{n: 2, J2: 2.8656, Kp: 3.0366", "{n: 3, J2: 2.8656, Kp: 3.0366", "h"),
])
def test_bad_parameters_one_line(tmp_path, old, new, match):
    d = _write(tmp_path, old, new)
    with pytest.raises(ParameterError, match=match) as exc:
        validate(d)
    assert "\n" not in str(exc.value)
    assert "parameters.yaml" in str(exc.value)


def test_unknown_key(tmp_path):
    d = _write(tmp_path, "link:\n", "bogus: 1\nlink:\n")
    with pytest.raises(ParameterError, match="unknown key 'bogus'"):
        load(d)

import shutil

import pytest

from replicate.forbes2012.params import load, validate
from replicate.params import ParameterError


def _edit(tmp_path, data_dir, old, new):
    shutil.copy(data_dir / "parameters.yaml", tmp_path / "parameters.yaml")
    p = tmp_path / "parameters.yaml"
    text = p.read_text()
    assert old in text
    p.write_text(text.replace(old, new, 1))
    return tmp_path


def test_loads(data_dir):
    P = validate(data_dir)
    assert P.loop.mu == 0.6 and P.hybrid.omega_c == 8.25 and P.hybrid.gamma1 == 0.85


@pytest.mark.parametrize("old,new,msg", [
    ("omega_c: {value: 8.25", "omega_c: {value: 0.0", "omega_c"),
    ("omega_c: {value: 8.25", "omega_c: {value: -1.0", "omega_c"),
    ("gamma1: {value: 0.85", "gamma1: {value: 0.0", "gamma1"),
    ("zeta_f: {value: 1.15", "zeta_f: {value: 0.0", "zeta_f"),
    ("zeta_f: {value: 1.15", "zeta_f: {value: -0.5", "zeta_f"),
    ("hub_inertia: {value: 6.4e-2", "hub_inertia: {value: -6.4e-2", "hub_inertia"),
    ("mu: {value: 0.6", "mu: {value: 1.6", "mu"),
    ("  seed: {value: 2012", "  seeds: {value: 2012", "seeds"),
])
def test_bad_input_is_one_line(tmp_path, data_dir, old, new, msg):
    d = _edit(tmp_path, data_dir, old, new)
    with pytest.raises(ParameterError) as exc:
        load(d)
    text = str(exc.value)
    assert "\n" not in text and msg in text and "parameters.yaml" in text

"""Both input scalings (errata E5): the flat keys are the primary's, the other is complete."""
import pytest

from replicate.params import ParameterError


@pytest.mark.parametrize("result,module", [("margins", "margins"), ("tracking", "tracking")])
def test_flat_keys_are_the_primary_scaling(values, P, result, module):
    import importlib

    keys = importlib.import_module(f"replicate.forbes2012.results.{module}").BY_SCALING
    v = values[result]
    for k in keys:
        by = v[f"{k}_by_scaling"]
        assert set(by) == {"tau", "tau_over_J_theta"}
        if v[k] is None or isinstance(v[k], bool):
            assert by[P.scaling.primary] == v[k], k
        else:
            assert by[P.scaling.primary] == pytest.approx(v[k], rel=1e-6), k


def test_scaling_parameters(P):
    other = P.for_scaling(P.scaling.other)
    assert P.for_scaling(P.scaling.primary) is P
    assert other.loop.input_lever == P.input_lever_of(P.scaling.other)
    assert P.input_lever_of("tau") == 1.0 and P.input_lever_of("tau_over_J_theta") == P.link.length
    assert other.calibrated.hub_damping == P.scaling.other_hub_damping
    with pytest.raises(ParameterError, match="unknown input scaling"):
        P.for_scaling("tau_over_J")


def test_other_scaling_hub_damping_is_its_omega_c_fit(P):
    """The other scaling's hub damping is calibrated to omega_c = 8.25 rad/s under it."""
    from replicate.forbes2012.calibration import fit_hub_damping

    bh = fit_hub_damping(P, 8.25, (0.1, 1.0), input_lever=P.input_lever_of(P.scaling.other), points=4001,
                         xtol=1e-6)
    assert bh == pytest.approx(P.scaling.other_hub_damping, rel=1e-4)


def test_bad_primary_scaling_is_a_one_line_error(tmp_path, data_dir):
    from replicate.forbes2012.params import load

    text = (data_dir / "parameters.yaml").read_text().replace("primary: {value: tau,", "primary: {value: torque,", 1)
    (tmp_path / "parameters.yaml").write_text(text)
    with pytest.raises(ParameterError, match="scaling: 'primary' must be one of"):
        load(tmp_path)

"""Fixtures of the robustness tests: the controllers that need no other result (the
forbes2011 adapter reads its designed controllers from results/, which a test does not
build; tests/robustness/test_forbes2011_adapter.py gives it a synthetic one)."""
import pytest

LOCAL = ["damaren2000_pd", "damaren2000_pd_sampled", "damaren2000_adaptive", "damaren2000_adaptive_sampled",
         "forbes2012_h2", "forbes2012_hybrid", "forbes2012_h2_ideal", "forbes2012_hybrid_ideal"]


@pytest.fixture(scope="session")
def local_controllers():
    return list(LOCAL)

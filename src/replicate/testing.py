"""The one test harness of every paper's ``tests/<paper>/test_published.py`` (a pytest plugin).

Each paper tests the same things against its data files: every row of
``data/<paper>/published.yaml`` is reproduced by the run (one test per row, named by the
row's id; a row with a written ``deviation`` is a strict xfail carrying that reason, so it
fails the day the row is reproduced; a row the run cannot decide, status ``unresolved``, is
an xfail carrying its ``why``), the verdict computed for every claim of
``claims.yaml`` from its evidence rows is the one recorded there (one test per claim), and
every erratum of ``errata.yaml`` names the test that shows its printed form failing.
:class:`Published` loads those files once and builds the tests; a paper's test file keeps
only the checks that are its own::

    from replicate.testing import Published

    PUBLISHED = Published("smith2024")
    test_published_number = PUBLISHED.number_test()  # the row's result from paper_values
    test_claim_verdict = PUBLISHED.claim_test()

The values a test compares come from a fixture returning ``{result: summary values}`` (as
``summary.json`` holds them), named by the ``values`` argument: a fixture name, or a
function of the row (or claim) that returns one. ``tests/conftest.py`` loads this module as
a plugin (``pytest_plugins = ["replicate.testing"]``), which gives two such fixtures, each
module-scoped and reading the test module's :class:`Published`:

``paper_values``
    every registered result of the paper computed in-process, in registry order, with the
    options ``workflow/config.yaml`` gives it (a result's ``needs`` from the earlier ones);
``built_values``
    the ``summary.json`` under ``results/`` of every result the rows name; a test that
    uses it skips (one line) while one is not built, and fails where one failed.

Only this module of ``replicate`` imports pytest (tests/test_testing.py checks it).
"""
from __future__ import annotations

import importlib
import types
from pathlib import Path
from typing import Any, Callable, Iterable

import pytest

from replicate.check import check_entry, load_published, pick, ref_results
from replicate.claims import load_claims, reading_verdicts, verdict
from replicate.errors import InputError

__all__ = ["Published", "HarnessError", "deviation_reason", "compute_results", "compute_values", "module_published",
           "paper_values", "built_values"]

#: how much of a deviation's text the xfail reason carries (``pytest -ra`` prints one line a test)
REASON_CHARS = 200


class HarnessError(InputError):
    """A test module or values fixture the harness cannot serve (one line naming it and the problem)."""


def deviation_reason(e: dict) -> str | None:
    """The strict-xfail reason of a published row with a written ``deviation``, else None."""
    text = " ".join(str(e.get("deviation", "")).split())
    return f"known deviation: {text[:REASON_CHARS]}" if text else None


def _fixture_name(values, item: dict) -> str:
    name = values(item) if callable(values) else values
    if not isinstance(name, str) or not name:
        raise HarnessError(f"values: a fixture name or a function returning one, got {name!r} for {item.get('id')!r}")
    return name


def compute_results(paper: str, root, results: Iterable[str] | None = None) -> dict:
    """``{result: Result}`` of the registered results of ``paper`` (all, or those named),
    computed in-process in registry order with the options ``root/workflow/config.yaml``
    gives each; a result's ``needs`` are the earlier ones' values as ``summary.json`` holds
    them (plain JSON types).

    A result's ``needs`` must be among the results computed before it (one-line
    :class:`HarnessError`); a result whose compute returns status ``failed`` fails the
    calling test (one line).
    """
    from replicate import registry
    from replicate.config import load_config
    from replicate.io.tables import jsonable

    root = Path(root)
    options = load_config(root / "workflow" / "config.yaml").get("options", {})
    want = None if results is None else set(results)
    out, values = {}, {}
    for e in registry.entries((paper,)):
        if want is not None and e.result not in want:
            continue
        args = (dict(options.get(f"{paper}/{e.result}", {})), root / "data" / paper)
        if e.needs:
            missing = [n for n in e.needs if n not in values]
            if missing:
                raise HarnessError(f"{paper}/{e.result}: needs {', '.join(missing)}, not computed before it")
            args += ({name: values[name] for name in e.needs},)
        res = importlib.import_module(e.module).compute(*args)
        if res.status != "ok":
            pytest.fail(f"{paper}/{e.result}: compute returned status {res.status}: {res.message}", pytrace=False)
        out[e.result], values[e.result] = res, jsonable(dict(res.values))
    return out


def compute_values(paper: str, root, results: Iterable[str] | None = None) -> dict:
    """``{result: values}`` of :func:`compute_results`, as ``summary.json`` holds them."""
    from replicate.io.tables import jsonable

    return {k: jsonable(dict(r.values)) for k, r in compute_results(paper, root, results).items()}


class Published:
    """``published.yaml``, ``claims.yaml`` and ``errata.yaml`` of one paper, and the tests
    they drive.

    Parameters
    ----------
    paper : str
        The paper's id (``data/<paper>/``; a registry paper for :meth:`compute`).
    root : path-like, optional
        The project root (default :data:`replicate.project.ROOT`).

    Attributes
    ----------
    entries : list of dict
        The published rows (:func:`replicate.check.load_published`).
    by_id : dict
        ``{row id: row}``.
    claims : list of dict
        The claims (:func:`replicate.claims.load_claims`; ``[]`` without a claims.yaml).
    """

    def __init__(self, paper: str, root=None):
        if root is None:
            from replicate.project import ROOT as root
        self.paper = paper
        self.root = Path(root)
        self.data = self.root / "data" / paper
        self.entries = load_published(self.data / "published.yaml")
        self.by_id = {e["id"]: e for e in self.entries}
        self.claims = load_claims(self.data / "claims.yaml", set(self.by_id))

    def __repr__(self) -> str:
        return f"Published({self.paper!r}: {len(self.entries)} rows, {len(self.claims)} claims)"

    # ------------------------------------------------------------------ rows and claims
    def param(self, e: dict, marks: Iterable = ()):
        """The ``pytest.param`` of one row: id the row's, a strict xfail where it has a deviation."""
        marks = list(marks)
        reason = deviation_reason(e)
        if reason:
            marks.append(pytest.mark.xfail(strict=True, reason=reason))
        return pytest.param(e, marks=marks, id=e["id"])

    def reproduced(self, e: dict, values: dict) -> Any:
        """The value row ``e`` names in ``values`` (``{result: summary values}``)."""
        if e["result"] not in values:
            raise HarnessError(f"{self.paper}: row {e['id']!r} names result {e['result']!r}, which the values "
                               f"fixture does not hold (it has {', '.join(values) or 'none'})")
        return pick(values[e["result"]], e)

    def row(self, e: dict, values: dict) -> dict:
        """The report row of ``e`` from ``values`` (``{result: summary values}``, which must hold
        every result its ``certificate`` or ``resolution`` reads)."""
        return check_entry(e, self.reproduced(e, values), values)

    def status(self, e: dict, values: dict) -> str:
        """The row's status as the report gives it (``reproduced``, ``deviation``, ``failed``,
        ``unresolved``)."""
        return self.row(e, values)["status"]

    def evidence(self, claim: dict) -> list[str]:
        """The row ids a claim's verdict reads: its evidence and the rows of its choices."""
        ids = list(claim.get("evidence", []))
        ids += [x for rows in claim.get("choices", {}).values() for x in rows if x not in ids]
        return ids

    def verdict(self, claim: dict, values: dict) -> tuple[str, str]:
        """``(verdict, why)`` of a claim from its evidence rows' statuses in ``values``."""
        rows = {x: self.row(self.by_id[x], values) for x in self.evidence(claim)}
        args = ({x: r["status"] for x, r in rows.items()}, {x: r["kind"] for x, r in rows.items()},
                {x: r["why"] for x, r in rows.items()}, {x: r["proxy"] for x, r in rows.items()})
        readings = reading_verdicts(claim, *args)
        if readings:  # a claim with readings has its primary reading's verdict (claims.evaluate)
            return readings[claim["primary"]]
        return verdict(claim, *args)

    # ------------------------------------------------------------------ the tests
    def number_test(self, values: str | Callable[[dict], str] = "paper_values",
                    marks: Callable[[dict], Iterable] | None = None):
        """The test of every published row (parametrized ``e``, one test per row).

        Parameters
        ----------
        values : str or callable
            The fixture that holds the row's result (``{result: summary values}``), or a
            function of the row that names it (rows needing a slow computation apart).
        marks : callable, optional
            A function of the row returning its marks (e.g. ``[pytest.mark.slow]``); the
            strict xfail of a deviation is added to them.
        """
        def test_published_number(request, e):
            """The row's reproduced value is within its tolerance of the printed one (an
            unresolved row, which the run cannot decide, is an xfail with its reason)."""
            row = self.row(e, request.getfixturevalue(_fixture_name(values, e)))
            if row["status"] == "unresolved":
                pytest.xfail(f"unresolved: {row['why'][:REASON_CHARS]}")
            assert row["status"] == "reproduced", (e["id"], row["reproduced"], e["value"], e["tolerance"])

        params = [self.param(e, marks(e) if marks else ()) for e in self.entries]
        return pytest.mark.parametrize("e", params)(test_published_number)

    def claim_test(self, values: str | Callable[[dict], str] = "paper_values",
                   marks: Callable[[dict], Iterable] | None = None):
        """The test of every claim (parametrized ``claim``, one test per claim): the verdict
        computed from its evidence rows equals the one recorded in claims.yaml. ``values``
        and ``marks`` as in :meth:`number_test`, functions of the claim."""
        def test_claim_verdict(request, claim):
            """The computed verdict is the recorded one."""
            got, why = self.verdict(claim, request.getfixturevalue(_fixture_name(values, claim)))
            assert got == claim.get("verdict"), (claim["id"], f"computed {got!r} ({why}), recorded "
                                                 f"{claim.get('verdict')!r}")

        params = [pytest.param(c, marks=list(marks(c)) if marks else [], id=c["id"]) for c in self.claims]
        return pytest.mark.parametrize("claim", params)(test_claim_verdict)

    def errata_problems(self, test_file: str = "test_errata.py", every: bool = True) -> list[str]:
        """What is wrong with the ``test:`` fields of ``errata.yaml``: each must name a test
        function of ``tests/<paper>/<test_file>`` that exists, and with ``every`` each
        erratum must name one. ``[]`` when nothing is (or the paper has no errata)."""
        from replicate.report import erratum_test_problem, load_errata

        here = f"tests/{self.paper}/{test_file}::"
        out = []
        for e in load_errata(self.data / "errata.yaml"):
            ref = e.get("test")
            if ref is None:
                if every:
                    out.append(f"erratum {e['id']!r} names no test (test: {here}test_<name>)")
            elif not ref.startswith(here):
                out.append(f"erratum {e['id']!r}: test {ref!r} is not in {here[:-2]}")
            else:
                problem = erratum_test_problem(ref, self.root)
                if problem:
                    out.append(f"erratum {e['id']!r}: {problem}")
        return out

    def errata_test(self, test_file: str = "test_errata.py", every: bool = True):
        """A test that :meth:`errata_problems` finds nothing (it fails on a malformed errata.yaml too)."""
        def test_every_erratum_names_a_test_here():
            """Every erratum names the test of this file that shows its printed form failing."""
            problems = self.errata_problems(test_file, every)
            assert not problems, "; ".join(problems)

        return test_every_erratum_names_a_test_here

    # ------------------------------------------------------------------ where values come from
    def compute(self, results: Iterable[str] | None = None) -> dict:
        """:func:`compute_values` of this paper."""
        return compute_values(self.paper, self.root, results)

    def built(self, *results: str) -> dict:
        """``{result: values}`` of the built ``results/<paper>/<result>/summary.json`` (default:
        every result the rows name, and those their resolutions read); skips the calling test (one line) while one is not
        built, fails it where one has status ``failed``."""
        from replicate.io.tables import read_summary

        out = {}
        for r in results or dict.fromkeys(x for e in self.entries for x in [e["result"], *ref_results(e)]):
            path = self.root / "results" / self.paper / r / "summary.json"
            if not path.is_file():
                pytest.skip(f"results/{self.paper}/{r} not built (run snakemake first)")
            doc = read_summary(path)
            if doc["status"] != "ok":
                pytest.fail(f"results/{self.paper}/{r}: built with status {doc['status']}: {doc.get('message', '')}",
                            pytrace=False)
            out[r] = doc["values"]
        return out


def module_published(module: types.ModuleType) -> Published:
    """The one :class:`Published` of a test module (whatever its name)."""
    found = [v for v in vars(module).values() if isinstance(v, Published)]
    if len(found) != 1:
        raise HarnessError(f"{module.__name__}: the harness's fixtures need exactly one replicate.testing.Published "
                           f"in the module, found {len(found)}")
    return found[0]


@pytest.fixture(scope="module")
def paper_values(request) -> dict:
    """Every result of the module's paper, computed in-process (:meth:`Published.compute`)."""
    return module_published(request.module).compute()


@pytest.fixture(scope="module")
def built_values(request) -> dict:
    """The built summaries of the results the module's rows name (:meth:`Published.built`)."""
    return module_published(request.module).built()

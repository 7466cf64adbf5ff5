"""A paper's verdict files, loaded once and validated into one object (:class:`PaperData`):
``data/<paper>/published.yaml`` (:func:`replicate.check.load_published`), ``claims.yaml``
(:func:`replicate.claims.load_claims`, every id it names a published row) and
``errata.yaml`` (:func:`load_errata`) and ``findings.yaml``
(:func:`replicate.findings.load_findings`; rows name them by ``finding``, claims by
``because``). The checks (:mod:`replicate.check`), the claims
(:mod:`replicate.claims`), the report (:mod:`replicate.report`) and DAG-build validation
(:mod:`replicate.validate`) all evaluate from it.

``errata.yaml`` is a list (or ``{errata: [...]}``) of ``{id, source, printed, right,
evidence}``, optionally ``entries: [published ids]`` and ``test: tests/<file>.py::test_<name>``
(the test that shows the printed form failing). A row outside its tolerance whose published
entry has ``erratum: <id>``, whose id equals an erratum id, or that an erratum lists under
``entries``, is a ``deviation`` explained by that erratum (:func:`replicate.check.apply_errata`).
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field
from pathlib import Path

from replicate.errors import InputError

__all__ = ["DataError", "PaperData", "load", "load_errata", "ERRATUM_KEYS", "check_erratum_test",
           "erratum_test_problem"]

ERRATUM_KEYS = ("id", "source", "printed", "right", "evidence")
_TEST_REF = re.compile(r"^(tests/[\w/.-]+\.py)::(test_\w+)$")


class DataError(InputError):
    """A malformed verdict file of a paper (one line naming file and key)."""


def check_erratum_test(ref, path: Path, eid: str) -> None:
    """An erratum's ``test: tests/<...>.py::test_name`` has that form; that the test exists
    is checked by ``tests/test_errata_refs.py`` (a tree without ``tests/`` still builds)."""
    if not (isinstance(ref, str) and _TEST_REF.match(ref)):
        raise DataError(f"{path}: erratum '{eid}': test {ref!r} is not 'tests/<file>.py::test_<name>'")


def erratum_test_problem(ref: str, root) -> str | None:
    """Why ``tests/<file>.py::test_<name>`` does not name a test function under ``root``
    (``None`` when it does)."""
    m = _TEST_REF.match(ref)
    test_file = Path(root) / m.group(1)
    if not test_file.is_file():
        return f"test file {m.group(1)} does not exist"
    if not re.search(rf"^def {m.group(2)}\(", test_file.read_text(), flags=re.M):
        return f"{m.group(1)} has no test function {m.group(2)}"
    return None


def load_errata(path) -> list[dict]:
    """``data/<paper>/errata.yaml`` (module docstring); ``[]`` when the file does not exist."""
    from replicate.params import load_items

    path = Path(path)
    items = load_items(path, "errata", DataError, bare_list=True)
    seen = set()
    for i, e in enumerate(items):
        for k in ERRATUM_KEYS:
            if k not in e or not str(e[k]).strip():
                raise DataError(f"{path}: erratum '{e.get('id', i)}': missing '{k}'")
        if e["id"] in seen:
            raise DataError(f"{path}: erratum '{e['id']}': duplicate id")
        seen.add(e["id"])
        ents = e.get("entries", [])
        if not isinstance(ents, list) or not all(isinstance(x, str) for x in ents):
            raise DataError(f"{path}: erratum '{e['id']}': 'entries' must be a list of published ids")
        if "test" in e:
            check_erratum_test(e["test"], path, e["id"])
    return items


@dataclass(frozen=True)
class PaperData:
    """One paper's verdict files, validated (:func:`load`)."""

    paper: str
    data_dir: Path
    published: tuple = ()
    claims: tuple = ()
    errata: tuple = ()
    pub_by_id: dict = field(default_factory=dict)
    findings: tuple = ()

    @property
    def published_path(self) -> Path:
        return self.data_dir / "published.yaml"

    @property
    def claims_path(self) -> Path:
        return self.data_dir / "claims.yaml"

    @property
    def findings_path(self) -> Path:
        return self.data_dir / "findings.yaml"

    @functools.cached_property
    def errata_by_id(self) -> dict:
        """``{erratum id: erratum}`` (built once per paper, not per row)."""
        return {e["id"]: e for e in self.errata}

    def erratum_of(self, row_id: str) -> dict | None:
        """The erratum that explains published row ``row_id``, if any: the one its entry names
        (``erratum: <id>``), the one with its id, or one that lists it under ``entries``."""
        by_id = self.errata_by_id
        entry = self.pub_by_id.get(row_id, {})
        return (by_id.get(entry.get("erratum")) or by_id.get(row_id)
                or next((e for e in reversed(self.errata) if row_id in e.get("entries", [])), None))


def load(data_dir, paper: str | None = None) -> PaperData:
    """The verdict files of ``data_dir`` (``data/<paper>/``), each validated; a missing file
    is empty. A published entry naming an erratum that ``errata.yaml`` lacks is a DataError."""
    from replicate.check import load_published
    from replicate.claims import load_claims
    from replicate.findings import load_findings

    data_dir = Path(data_dir)
    pub_path = data_dir / "published.yaml"
    published = load_published(pub_path) if pub_path.is_file() else []
    errata = load_errata(data_dir / "errata.yaml")
    ids = {e["id"] for e in errata}
    for p in published:
        if "erratum" in p and p["erratum"] not in ids:
            raise DataError(f"{pub_path}: entry '{p['id']}': erratum '{p['erratum']}' not in "
                            f"{data_dir / 'errata.yaml'}")
    pub_by_id = {p["id"]: p for p in published}
    claims = load_claims(data_dir / "claims.yaml", set(pub_by_id))
    findings = load_findings(data_dir / "findings.yaml", set(pub_by_id))
    _check_references(pub_path, data_dir / "claims.yaml", published, pub_by_id, claims, {f["id"] for f in findings})
    return PaperData(paper or data_dir.name, data_dir, tuple(published), tuple(claims), tuple(errata), pub_by_id,
                     tuple(findings))


def _check_references(pub_path, claims_path, published, pub_by_id, claims, finding_ids) -> None:
    """The fields that tie rows and claims to findings and to each other: a row's ``finding``
    and a claim's ``because`` name findings of findings.yaml; a row's ``same_as`` names another
    row that is not itself a ``same_as`` (one check, counted once); ``group`` is a name."""
    for p in published:
        where = f"{pub_path}: entry '{p['id']}'"
        if "finding" in p and p["finding"] not in finding_ids:
            raise DataError(f"{where}: finding {p['finding']!r} is not an id of findings.yaml")
        if "same_as" in p:
            other = pub_by_id.get(p["same_as"])
            if other is None or p["same_as"] == p["id"]:
                raise DataError(f"{where}: same_as {p['same_as']!r} is not the id of another row")
            if "same_as" in other:
                raise DataError(f"{where}: same_as {p['same_as']!r} is itself a same_as row (name the row that counts)")
        if "distinct" in p and not (isinstance(p["distinct"], str) and p["distinct"].strip()):
            raise DataError(f"{where}: distinct must say why an equal value of another row is a different check")
        if "group" in p and not (isinstance(p["group"], str) and p["group"].strip()):
            raise DataError(f"{where}: group must be a name shared by the rows of one set of printed numbers")
    for c in claims:
        for f in c.get("because", []):
            if f not in finding_ids:
                raise DataError(f"{claims_path}: claim '{c['id']}': because {f!r} is not an id of findings.yaml")

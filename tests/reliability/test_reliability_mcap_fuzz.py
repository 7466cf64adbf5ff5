"""Issue 6, part 3: corrupt logs. Seeded truncations, bit flips, splices (and byte runs,
duplications, deletions) of MCAP files written by the pipeline, through ``read_log`` and
the diff function in this process, and a few dozen through ``python -m replicate diff``:
no crash, no hang, and every file either decodes exactly as the original or is rejected
with a one-line error. A file that reads without error but differs is a failure.
"""
from concurrent.futures import ThreadPoolExecutor

import pytest

import reliability_support as rs

N_MUTATIONS = 1200
SEED = 20001122


@pytest.fixture(scope="module")
def fuzz(tmp_path_factory):
    work = tmp_path_factory.mktemp("fuzz")
    seeds = rs.fuzz_seeds(work / "seeds")
    return seeds, rs.fuzz_logs(seeds, N_MUTATIONS, SEED, work / "mutated")


def test_seed_logs_read_back(fuzz):
    seeds, _ = fuzz
    assert len(seeds) >= 3
    for s in seeds:
        rs.decode_log(s)  # raises on failure


def test_no_crash_no_hang_no_silent_misread(fuzz):
    _, res = fuzz
    c = res["counts"]
    assert res["n"] >= 1000
    assert c.get("recovered", 0) + c.get("rejected", 0) == res["n"], (c, res["examples"])
    for bad in ("wrong", "crash", "hang", "bad-message", "diff_inconsistent"):
        assert c.get(bad, 0) == 0, (bad, res["examples"].get(bad))
    # both outcomes occur: the corpus is not trivially all-rejected or all-clean
    assert c["rejected"] > 0.5 * res["n"] and c.get("recovered", 0) > 0, c


def test_every_mutation_kind_exercised(fuzz):
    _, res = fuzz
    kinds = {k.split("/")[0] for k in res["by_kind"]}
    assert kinds == set(rs.MUTATIONS)


def test_diff_function_was_exercised(fuzz):
    _, res = fuzz
    pytest.importorskip("replicate.diff")
    assert res["counts"].get("diffed", 0) == res["n"]


def test_truncated_or_flipped_log_is_rejected_not_shortened(tmp_path, fuzz):
    """The two classic ways a log silently loses data: cut at any record boundary of the
    data section, or a flipped bit inside a chunk's compressed messages."""
    import numpy as np

    from replicate.io.mcaplog import LogError, read_log

    from replicate.io.mcap_reader import data_section_end

    seeds, _ = fuzz
    data = seeds[0].read_bytes()
    end, crc_checked = data_section_end(data)
    assert crc_checked, "pipeline logs carry a data-section CRC"
    for cut in np.linspace(8, end - 1, 25).astype(int):
        p = tmp_path / f"cut{cut}.mcap"
        p.write_bytes(data[:cut])
        with pytest.raises(LogError):
            read_log(p)
    b = bytearray(data)
    b[len(b) // 3] ^= 0x10
    p = tmp_path / "flip.mcap"
    p.write_bytes(bytes(b))
    with pytest.raises(LogError, match="CRC|not a readable"):
        read_log(p)


def test_mutated_logs_through_the_command_line(fuzz):
    """A few dozen of the mutated files through ``python -m replicate diff``: exit 0 (equal)
    only where the reader recovered the file, otherwise exit 2 with one line on stderr."""
    pytest.importorskip("replicate.diff")
    _, res = fuzz
    files = res["files"]
    recovered = [f for f in files if f[2] == "recovered"][:6]
    rejected = [f for f in files if f[2] == "rejected"]
    picked = recovered + rejected[:: max(1, len(rejected) // (30 - len(recovered)))][: 30 - len(recovered)]
    assert len(picked) >= 24

    def run(item):
        path, seed, verdict = item
        return item, rs.cli_diff(seed, path)

    with ThreadPoolExecutor(max_workers=2) as pool:
        outcomes = list(pool.map(run, picked))
    problems = []
    for (path, seed, verdict), r in outcomes:
        err = [ln for ln in r.stderr.splitlines() if ln.strip()]
        if "Traceback" in r.stderr:
            problems.append(f"{path.name}: traceback")
        elif r.returncode == 0:
            if verdict != "recovered":
                problems.append(f"{path.name}: diff says equal, reader {verdict}")
        elif r.returncode == 2:
            if len(err) != 1 or not err[0].startswith(rs.ERROR_PREFIX):
                problems.append(f"{path.name}: exit 2 without a one-line error: {err}")
        else:
            problems.append(f"{path.name}: exit {r.returncode}: {r.stdout[-300:]} {r.stderr[-300:]}")
    assert not problems, problems

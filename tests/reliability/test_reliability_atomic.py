"""Issue 6, part 2 (the unit level): no partially written file at a final output path.

Every output (MCAP logs, summaries, systems.json, check files, figures, the report) goes
through :func:`replicate.io.atomic.atomic_write_bytes`: a temporary name in the same
directory, fsync, then rename. The DAG-level kill test is in ``test_reliability_dag.py``.
"""
import os
import re
from pathlib import Path

import numpy as np
import pytest

from replicate.runtime.result import Series
from replicate.io import atomic, mcap_reader, mcaplog
from replicate.io.atomic import atomic_write_bytes
from replicate.io.mcaplog import read_log, write_series

SRC = Path(mcaplog.__file__).resolve().parents[1]


class _Killed(BaseException):
    """Stands in for the process dying at that instant (not an Exception: nothing catches it)."""


@pytest.mark.parametrize("where", ["write", "fsync", "replace"])
def test_interrupted_write_leaves_the_final_path_untouched(where, tmp_path, monkeypatch):
    path = tmp_path / "summary.json"
    atomic_write_bytes(path, b'{"old": 1}\n')

    class Os:
        def __getattr__(self, name):
            return getattr(os, name)

    fake = Os()
    if where == "write":
        class F:
            def __init__(self, fh):
                self.fh = fh

            def write(self, data):
                self.fh.write(data[:3])
                raise _Killed()

            def __getattr__(self, n):
                return getattr(self.fh, n)

            def __enter__(self):
                return self

            def __exit__(self, *a):
                return self.fh.__exit__(*a)

        fake.fdopen = lambda *a, **k: F(os.fdopen(*a, **k))
    elif where == "fsync":
        fake.fsync = lambda fd: (_ for _ in ()).throw(_Killed())
    else:
        fake.replace = lambda a, b: (_ for _ in ()).throw(_Killed())
    monkeypatch.setattr(atomic, "os", fake)
    with pytest.raises(_Killed):
        atomic_write_bytes(path, b'{"new": 2, "padding": "' + b"x" * 10000 + b'"}\n')
    monkeypatch.undo()
    assert path.read_bytes() == b'{"old": 1}\n'
    assert not list(tmp_path.glob(".*.tmp")), "temporary file not cleaned up"


def test_stale_temporary_files_of_a_killed_run_are_removed(tmp_path):
    stale = tmp_path / ".pd.mcap.k1ll3d.tmp"
    stale.write_bytes(b"\x89MCAP0\r\n half")
    other = tmp_path / ".ff.mcap.k1ll3d.tmp"  # another output's leftover is not touched by this write
    other.write_bytes(b"x")
    write_series(tmp_path / "pd.mcap", Series("pd", np.arange(3.0), {"/y": {"v": np.ones(3)}}, units={"v": "1"}), {},
                 {})
    assert not stale.exists() and other.exists()
    assert read_log(tmp_path / "pd.mcap").channels["/y"]["v"].tolist() == [1.0, 1.0, 1.0]


def test_outputs_get_the_usual_permissions(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    atomic_write_bytes(tmp_path / "a.json", b"{}")
    assert (tmp_path / "a.json").stat().st_mode & 0o777 == 0o666 & ~mask


def test_logs_carry_a_data_section_crc(tmp_path):
    write_series(tmp_path / "a.mcap", Series("a", np.arange(4.0), {"/y": {"v": np.arange(4.0)}}, units={"v": "1"}),
                 {"m": {"k": 1}}, {})
    end, checked = mcap_reader.data_section_end((tmp_path / "a.mcap").read_bytes())
    assert checked and end > 0


WRITE = re.compile(r"\.write_text\(|\.write_bytes\(|open\([^)]*['\"](w|wb|a|ab|x|w\+)['\"]|savefig\(|"
                   r"\.to_csv\(|json\.dump\(|np\.save|shutil\.copy")


def test_every_output_goes_through_atomic_write():
    """No module under src/replicate writes a file directly (figures save to a buffer)."""
    offenders = []
    for p in sorted(SRC.rglob("*.py")):
        for i, line in enumerate(p.read_text().splitlines(), 1):
            code = line.split("#")[0]
            if not WRITE.search(code):
                continue
            rel = p.relative_to(SRC).as_posix()
            if rel == "io/atomic.py" and "os.fdopen(fd" in code:  # atomic_write_bytes itself
                continue
            if "savefig(buf" in code:
                continue
            offenders.append(f"{rel}:{i}: {line.strip()}")
    assert not offenders, "direct file writes (use replicate.io.atomic.atomic_write_bytes):\n" + "\n".join(offenders)

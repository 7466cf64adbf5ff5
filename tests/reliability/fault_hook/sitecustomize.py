"""Fault injection for the interruption test (never on the path of a normal run).

The DAG tests copy this file into the tree copy's ``src/`` (every job runs with
``PYTHONPATH=src``). A job started with ``REPLICATE_FAULT_SLOW_WRITE=<s>`` runs the real
:func:`replicate.io.atomic.atomic_write_bytes` (every MCAP log, summary, systems.json and
figure goes through it), except that writing the temporary file stops for ``<s>`` seconds
halfway through, so the test can SIGKILL the run while a file is being written.
"""
import os

_DELAY = float(os.environ.get("REPLICATE_FAULT_SLOW_WRITE", "0") or 0)


class _SlowFile:
    def __init__(self, fh):
        self._fh = fh

    def write(self, data):
        import time

        half = len(data) // 2
        self._fh.write(data[:half])
        self._fh.flush()
        time.sleep(_DELAY)
        return half + self._fh.write(data[half:])

    def __getattr__(self, name):
        return getattr(self._fh, name)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return self._fh.__exit__(*exc)


class _OsProxy:
    """``os`` as seen by replicate.io.atomic: the same, but ``fdopen`` files write slowly."""

    def __getattr__(self, name):
        return getattr(os, name)

    @staticmethod
    def fdopen(*args, **kwargs):
        return _SlowFile(os.fdopen(*args, **kwargs))


if _DELAY > 0:
    import replicate.io.atomic as _atomic

    _atomic.os = _OsProxy()

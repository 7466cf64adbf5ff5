"""The runtime layer: what a computation returns and raises (:mod:`.result`: Result, Values,
Series, ComputeError) and how its independent pieces run in worker processes
(:mod:`.parallel`). Above :mod:`replicate.core` (pure math) and :mod:`replicate.io` (files),
below the papers (docs/architecture.md)."""

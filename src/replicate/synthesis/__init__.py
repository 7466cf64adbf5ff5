"""SPR-constrained H2 synthesis by sequential LMIs, certified at every iterate, from a
cold start (issue 15; a pseudo-paper of the registry, like ``robustness``).

Not yet registered: its result reads the forbes2011 results (``full_order``,
``third_order``, ``table2`` summaries and ``full_order/systems.json``), and the registry's
``needs`` only names results of the same paper. Run it by hand:
``python -m replicate.synthesis`` (writes ``results/synthesis/forbes2011_spr_h2/summary.json``).
"""
RESULTS: list = []

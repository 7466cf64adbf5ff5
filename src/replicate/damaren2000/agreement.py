"""Sec. 5's "The agreement is quite good" between mu* and the stability boundary mu_cr
(Damaren 2000, Table 2), under the criterion fixed first in ``parameters.yaml``
(choices.agreement_quite_good: |mu_cr - mu*| <= threshold in every row; criteria.yaml
agreement_quite_good). Numbers in, numbers out."""
from __future__ import annotations

__all__ = ["gaps", "quite_good"]


def gaps(mu_star, mu_cr) -> list:
    """|mu_cr - mu*| per row (None where mu_cr is None: no boundary to agree with)."""
    return [None if m is None else abs(float(m) - float(s)) for s, m in zip(mu_star, mu_cr)]


def quite_good(mu_star, mu_cr, threshold: float) -> bool:
    """True when every row has a boundary and its gap is at most ``threshold``."""
    g = gaps(mu_star, mu_cr)
    return bool(g) and all(x is not None and x <= threshold for x in g)

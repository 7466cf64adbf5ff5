"""The result modules of ``robustness``: one per registry result, named like it
(``replicate.robustness.results.<result>.compute``)."""

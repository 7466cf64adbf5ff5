"""The result modules of ``forbes2011``: one per registry result, named like it
(``replicate.forbes2011.results.<result>.compute``)."""

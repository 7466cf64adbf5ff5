"""The result modules of ``forbes2012``: one per registry result, named like it
(``replicate.forbes2012.results.<result>.compute``)."""

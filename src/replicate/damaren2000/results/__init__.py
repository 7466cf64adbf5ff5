"""The result modules of ``damaren2000``: one per registry result, named like it
(``replicate.damaren2000.results.<result>.compute``)."""

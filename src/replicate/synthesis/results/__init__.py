"""The result modules of ``synthesis``: one per registry result, named like it
(``replicate.synthesis.results.<result>.compute``)."""

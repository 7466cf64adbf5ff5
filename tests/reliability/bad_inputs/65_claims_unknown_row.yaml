# a claim whose evidence names a row id that published.yaml does not have
target: data/damaren2000/claims.yaml
content: |
  paper: damaren2000
  claims:
    - id: mu_star_formula
      claim: "mu* = J3/(J1 + J2 + J3)"
      source: "Sec. 5"
      evidence: [mu_star_nominal, mu_star_nomimal]
      verdict: reproduced
expect: "data/damaren2000/claims.yaml: claim 'mu_star_formula': evidence row 'mu_star_nomimal' is not an id of published.yaml"

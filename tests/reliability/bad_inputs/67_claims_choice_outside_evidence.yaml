# a choice that names a row the claim's flat evidence list does not hold
target: data/damaren2000/claims.yaml
content: |
  paper: damaren2000
  claims:
    - id: mu_star_formula
      claim: "mu* = J3/(J1 + J2 + J3)"
      source: "Sec. 5"
      evidence: [mu_star_nominal]
      choices:
        "one": [mu_star_nominal]
        "two": [table2_mu_star_1]
expect: "data/damaren2000/claims.yaml: claim 'mu_star_formula': choice 'two' names row 'table2_mu_star_1', which is not in 'evidence'"

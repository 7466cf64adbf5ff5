# a claim with a verdict that is not one of the four
target: data/damaren2000/claims.yaml
content: |
  paper: damaren2000
  claims:
    - id: mu_star_formula
      claim: "mu* = J3/(J1 + J2 + J3)"
      source: "Sec. 5"
      evidence: [mu_star_nominal]
      verdict: mostly
expect: "data/damaren2000/claims.yaml: claim 'mu_star_formula': verdict 'mostly' not one of reproduced, not reproduced, depends, untestable"

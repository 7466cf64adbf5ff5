# a published entry of the retired kind 'reproduced' (it collided with the status of that name)
target: data/damaren2000/published.yaml
content: |
  paper: damaren2000
  entries:
    - id: mu_star_nominal
      result: model
      key: mu_star
      quantity: "mu*"
      value: 0.973
      printed: "0.973"
      source: "Sec. 5"
      kind: reproduced
      tolerance: {abs: 0.0005, rel: 0}
      reason: "printed to three decimals"
expect: "data/damaren2000/published.yaml: entry 'mu_star_nominal': kind 'reproduced' not one of prediction, experimental, calibrated, design input, by construction"

# a calibrated entry whose fit names no result or module of the paper
target: data/damaren2000/published.yaml
content: |
  paper: damaren2000
  entries:
    - id: table2_mu_cr_1
      result: table2
      key: mu_cr
      index: 0
      quantity: "mu_cr (row 1)"
      value: 0.95
      printed: "0.95"
      source: "Table 2, row 1"
      kind: calibrated
      fit: damaren2000/tabel2
      tolerance: {abs: 0.005, rel: 0}
      reason: "printed to two decimals"
expect: "data/damaren2000/published.yaml: entry 'table2_mu_cr_1': fit 'damaren2000/tabel2' names neither a result of damaren2000 nor a module"

# negative seed
target: workflow/config.yaml
content: "papers: [robustness]\noptions:\n  robustness/montecarlo: {seed: -1}\n"
expect: "key 'options.robustness/montecarlo.seed': -1 is less than the minimum of 0"

# one trajectory period: the tracking results read the steady state after the first period
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/fig4: {periods: 1}\n"
expect: "key 'options.damaren2000/fig4.periods': 1 is less than the minimum of 2"

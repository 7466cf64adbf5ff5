# periods below its minimum
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/fig4: {periods: 0}\n"
expect: "key 'options.damaren2000/fig4.periods': 0 is less than the minimum of 2"

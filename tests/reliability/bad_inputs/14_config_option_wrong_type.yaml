# integer option given as a string
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/fig4: {periods: \"5\"}\n"
expect: "key 'options.damaren2000/fig4.periods': '5' is not of type 'integer'"

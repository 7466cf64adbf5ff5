# unit written into a number field
target: workflow/config.yaml
content: "papers: [forbes2011]\noptions:\n  forbes2011/table4: {horizon: 10 s}\n"
expect: "key 'options.forbes2011/table4.horizon': '10 s' is not of type 'number'"

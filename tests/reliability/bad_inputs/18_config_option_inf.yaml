# infinite horizon
target: workflow/config.yaml
content: "papers: [forbes2011]\noptions:\n  forbes2011/table4: {horizon: .inf}\n"
expect: "key 'options.forbes2011/table4.horizon': must be finite, got inf"

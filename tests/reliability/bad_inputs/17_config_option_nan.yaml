# NaN horizon
target: workflow/config.yaml
content: "papers: [forbes2011]\noptions:\n  forbes2011/table4: {horizon: .nan}\n"
expect: "key 'options.forbes2011/table4.horizon': must be finite, got nan"

# NaN horizon
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/model: {horizon: .nan}\n"
expect: "key 'options.damaren2000/model.horizon': must be finite, got nan"

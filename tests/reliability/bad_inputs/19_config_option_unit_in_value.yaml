# unit written into a number field
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/model: {horizon: 10 s}\n"
expect: "key 'options.damaren2000/model.horizon': '10 s' is not of type 'number'"

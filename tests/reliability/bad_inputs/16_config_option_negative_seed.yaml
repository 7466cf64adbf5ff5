# negative seed
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/model: {seed: -1}\n"
expect: "key 'options.damaren2000/model.seed': -1 is less than the minimum of 0"

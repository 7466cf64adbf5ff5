# unknown option name (typo of periods)
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/model: {period: 2}\n"
expect: "key 'options.damaren2000/model': Additional properties are not allowed ('period' was unexpected)"

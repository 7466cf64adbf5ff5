# unknown option name (typo of periods)
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions:\n  damaren2000/fig4: {period: 2}\n"
expect: "key 'options.damaren2000/fig4.period': damaren2000/fig4 takes no option 'period' (it takes: periods)"

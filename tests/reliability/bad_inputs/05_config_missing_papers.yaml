# required key papers missing
target: workflow/config.yaml
content: "exclude: []\noptions: {}\n"
expect: "key 'top level': 'papers' is a required property"

# options is a list
target: workflow/config.yaml
content: "papers: [damaren2000]\noptions: [damaren2000/model]\n"
expect: "key 'options': ['damaren2000/model'] is not of type 'object'"

# empty file
target: workflow/config.yaml
content: ""
expect: "file is empty"

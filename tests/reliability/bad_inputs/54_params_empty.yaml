# empty file
target: data/damaren2000/parameters.yaml
content: ""
expect: "file is empty"

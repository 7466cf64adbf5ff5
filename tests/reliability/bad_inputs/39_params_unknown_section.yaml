# misspelt section name
target: data/damaren2000/parameters.yaml
edit:
  - old: "\ncontroller:\n"
    new: "\ncontroler:\n"
expect: "unknown key 'controler'"

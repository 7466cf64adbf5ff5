# not UTF-8: the file is written in Latin-1 (the comment's é is byte 0xE9)
target: workflow/config.yaml
content: "papers: [damaren2000]  # café\n"
encoding: latin-1
expect: "not UTF-8 text"

# papers given twice (Snakemake alone keeps the last silently)
target: workflow/config.yaml
content: "papers: [damaren2000]\npapers: [forbes2011]\n"
expect: "duplicate key 'papers' (line 2)"

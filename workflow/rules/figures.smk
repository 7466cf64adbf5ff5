# One rule per figure: figures/<paper>/<name>.{png,pdf} (under runs/NAME/ for a named run:
# OUT, common.smk), drawn only from the run's saved results,
# so editing a figure module reruns that figure and nothing else. The outputs are update():
# Snakemake does not delete them before the job, because the job compares what it draws with
# the marks record of the committed files and leaves files that draw the same within the
# declared precision byte for byte as they are (replicate.figures_common.save).
for paper, fig in FIGURES:

    rule:
        name:
            f"figure_{paper}_{fig.name}"
        input:
            figure_inputs(paper, fig),
        output:
            png=report(
                update(f"{OUT}figures/{paper}/{fig.name}.png"),
                caption="../report/figure.rst",
                category=paper,
                labels={"figure": fig.name, "results": ", ".join(fig.results)},
            ),
            pdf=update(f"{OUT}figures/{paper}/{fig.name}.pdf"),
            marks=update(f"{OUT}figures/{paper}/{fig.name}.marks.json.gz"),
        log:
            f"{OUT}results/logs/{paper}/figure_{fig.name}.log",
        params:
            py=PY,
            paper=paper,
            name=fig.name,
            caption=fig.caption,
        shell:
            f"PYTHONPATH=src {{params.py}} -m replicate figure {{params.paper}} {{params.name}} --into {INTO}"
            " > {log} 2>&1"

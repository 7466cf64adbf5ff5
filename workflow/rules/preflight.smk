# Runs before Snakemake reads workflow/config.yaml: a YAML syntax error, an empty file or a
# duplicate key there stops the run with one line naming file, line and problem (Snakemake's
# own loader names neither, and keeps the last of two duplicate keys silently).
import sys
from pathlib import Path

sys.path.insert(0, str(Path(workflow.basedir) / "src"))

from replicate.params import ParameterError  # noqa: E402
from replicate.validate import preflight  # noqa: E402

if Path("workflow/config.yaml").is_file():
    try:
        preflight("workflow/config.yaml")
    except ParameterError as exc:
        sys.stderr.write(f"replicate: error: {exc}\n")
        sys.exit(1)

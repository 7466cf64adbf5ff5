"""Parameters of this paper (placeholder until the paper's package lands)."""


def validate(data_dir):
    """Load every parameter file of this paper through its dataclasses (raises ParameterError)."""
    return None

$schema: "https://json-schema.org/draft/2020-12/schema"
title: replicate workflow config
description: What to build (workflow/config.yaml). Physics lives in data/<paper>/*.yaml.
type: object
additionalProperties: false
required: [papers]
properties:
  papers:
    description: Papers to build, in order.
    type: array
    minItems: 1
    uniqueItems: true
    items:
      type: string
      description: "a paper the registry discovers (replicate.registry.papers; the validator fills the enum in)"
  run:
    description: >-
      A named run (README "Runs"): everything it builds goes to runs/<run>/ (results, figures,
      report, run.json) and the workspace's results/ and figures/ stay as they are. Unset or
      null: the workspace is the run. 'scratch' (python -m replicate compute's) and 'results'
      (the workspace) are reserved (replicate.project.run_name_problem).
    type: [string, "null"]
    pattern: "^[A-Za-z0-9][A-Za-z0-9_-]*$"
  exclude:
    description: Results to leave out, as "paper/result".
    type: array
    uniqueItems: true
    items: {type: string, pattern: "^[a-z0-9]+/[a-z0-9_]+$"}
  options:
    description: Per-result options passed to compute(), keyed "paper/result".
    type: object
    propertyNames: {pattern: "^[a-z0-9]+/[a-z0-9_]+$"}
    additionalProperties:
      type: object
      description: "the result's options: each result declares the ones it takes (replicate.registry.Entry.options, checked by replicate.config.validate_config); any other is refused, naming the result"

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
      description: "one of replicate.registry.PAPERS (the validator fills the enum in from the registry)"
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
      additionalProperties: false
      properties:
        periods: {type: integer, minimum: 2, maximum: 100, description: "damaren2000 tracking: trajectory periods of 2T to simulate (>= 2: the steady state is read after the first)"}
        seed: {type: integer, minimum: 0, description: "numpy default_rng seed"}
        n_samples: {type: integer, minimum: 1, maximum: 1000000}
        n_shards: {type: integer, minimum: 1, maximum: 10000}
        controllers: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "subset to sweep (robustness/montecarlo)"}
        horizon: {type: number, exclusiveMinimum: 0, description: "simulation horizon [s]"}
        grid_points: {type: integer, minimum: 10, maximum: 1000000}
        max_modes: {type: integer, minimum: 1, maximum: 50}
        weights_family: {enum: [position_noise, torque_noise], description: "forbes2011 two-link weight family (default position_noise; torque_noise is the earlier choice)"}
        workers: {type: integer, minimum: 1, maximum: 64, description: "forbes2011 calibration and two-link designs: forked worker processes (default 2; results do not depend on it)"}
        weight_scale: {type: number, exclusiveMinimum: 0, description: "forbes2011 two-link: multiplier of the family's weights (J2 scales with it)"}
        solver: {enum: [CLARABEL, SCS], description: "synthesis: cvxpy solver of the LMI steps"}
        mm_iterations: {type: integer, minimum: 0, maximum: 1000, description: "synthesis: majorize-minimize LMI steps"}
        qn_iterations: {type: integer, minimum: 0, maximum: 10000, description: "synthesis: quasi-Newton LMI steps"}
        solver_survey: {type: boolean, description: "synthesis: also run the cvxpy solver survey (about 30 s; outside the default DAG)"}
        twolink: {type: boolean, description: "synthesis: also the two-link MIMO case (about a minute)"}
        twolink_qn_iterations: {type: integer, minimum: 0, maximum: 10000, description: "synthesis: quasi-Newton steps of the two-link case"}

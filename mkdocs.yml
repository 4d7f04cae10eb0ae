site_name: tpsim
site_description: Trajectory prediction of heterogeneous traffic, TrafficPredict on ApolloScape, stress-tested on SUMO and highway-env traffic.
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  _hooks.py
hooks:
  - docs/_hooks.py
theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - search.highlight
    - content.code.copy
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.details
validation:
  nav:
    omitted_files: info
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Concepts:
      - The trajectory format: concepts/format.md
      - Scenarios: concepts/scenarios.md
      - The observation model: concepts/observation.md
      - Realism: concepts/realism.md
      - Behaviour calibration: concepts/behaviour.md
      - Predictors: concepts/predictors.md
      - Training: concepts/training.md
      - Metrics: concepts/metrics.md
      - Sweeps: concepts/sweeps.md
      - Envs and planners: concepts/envs.md
      - Figures, failure mining and clips: concepts/figures.md
  - Commands: []  # filled by docs/_hooks.py from `tpsim --help`
  - How-tos:
      - How-tos and what they touch: howto/index.md
      - Add a simulator: howto/add-simulator.md
      - Add a predictor: howto/add-predictor.md
      - Add a metric: howto/add-metric.md
      - Add an observation-model term: howto/add-observation-term.md
      - Add a scenario: howto/add-scenario.md
  - Results:
      - All result files: results/index.md
      - Accuracy on ApolloScape: results/accuracy.md
      - Transfer: results/transfer.md
      - Realism: results/realism.md
      - Behaviour calibration: results/behaviour.md
      - Stress-test sweeps: results/sweeps.md
      - Closed loop: results/closed-loop.md
      - Failure cases: results/inspect.md
      - Speed: results/speed.md
      - Robustness: results/robustness.md
  - Development: development.md

site_name: tomcli
site_description: A command-line Theory-of-Mind engine with Dynamic Epistemic Logic
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
hooks:
  - docs/hooks/cli_reference.py
exclude_docs: |
  hooks/
  design/tables/
validation:
  links:
    anchors: warn
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: [docs]
      check_paths: true
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            show_source: false
            show_root_heading: true
            members_order: source
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - Guides:
      - The story language: guide/story-language.md
      - Questions: guide/questions.md
      - Why? explanations: guide/why.md
      - The shell and tom listen: guide/shell.md
      - run, check and expectations: guide/run-and-check.md
      - Drawing: guide/drawing.md
      - Evaluation on ToMi and Hi-ToM: guide/evaluation.md
      - Tracking and perception: guide/tracking.md
      - Speech and Pepper: guide/speech.md
      - Telling, trust and plausibility: guide/telling.md
      - The robot's own mind: guide/mind.md
      - Goals and plans: guide/planning.md
      - The Python API: guide/python-api.md
  - Reference:
      - The tom command: reference/cli.md
      - Python API: reference/api.md
      - JSON schemas: reference/schemas.md
      - Exit codes and limits: reference/exit-codes.md
  - Design:
      - Layers: design/layers.md
      - Engines: design/engines.md
      - Beyond the paper: design/beyond-the-paper.md
      - Scale: design/scale.md

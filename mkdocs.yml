# The documentation site: `make docs` builds it into site/ with `mkdocs build --strict`.
# Offline by design (tests/docs/test_site.py checks the HTML): no web fonts, no CDN scripts.
site_name: impulso
site_description: Orbit and attitude of small satellites actuated by micro-thrusters
docs_dir: docs
site_dir: site
strict: true
exclude_docs: |
  reference/*.py
  layouts/*.py
theme:
  name: material
  font: false          # no Google Fonts: the system's
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
    - search.suggest
  palette:
    - scheme: default
      primary: indigo
hooks:
  - docs/reference/hooks.py
plugins:
  - search
  - mkdocs-jupyter:
      execute: false           # stored outputs: `make notebooks` refreshes them, the tests run them
      include_source: true
      include_requirejs: false
      ignore_h1_titles: false
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            docstring_style: null   # our docstrings are prose in Markdown
            show_source: false
            show_root_heading: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            filters: ["!^_"]
            heading_level: 2
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
validation:
  omitted_files: info
  absolute_links: info
  unrecognized_links: warn
  anchors: info
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Guides:
      - Scenarios: scenario.md
      - Conventions: conventions.md
      - Models: models.md
      - Environment: environment.md
      - Validation: validation.md
      - Accuracy: accuracy.md
      - Control: control.md
      - Burn planning: plan.md
      - Thruster layouts:
          - layouts.md
          - cube8: layouts/cube8.md
          - thesis: layouts/thesis.md
          - thesis-single: layouts/thesis-single.md
          - thesis-opposite: layouts/thesis-opposite.md
          - thesis-collinear: layouts/thesis-collinear.md
          - cubesat-1u: layouts/cubesat-1u.md
          - cubesat-3u: layouts/cubesat-3u.md
          - cubesat-6u: layouts/cubesat-6u.md
          - cubesat-3u-control: layouts/cubesat-3u-control.md
      - Campaigns: campaigns.md
      - Software in the loop: sil.md
      - Exports: exports.md
      - Web app and HTTP API: web.md
      - Benchmarks: benchmarks.md
  - Notebooks:
      - "Thesis, chapter 5": examples/thesis_chapter5.ipynb
      - A burn and its orbit: examples/burn_and_orbit.ipynb
      - Two attitude models: examples/attitude_models.ipynb
      - Detumble: examples/detumble.ipynb
      - A campaign: examples/campaign.ipynb
      - A lifetime study: examples/lifetime.ipynb
  - Presets:
      - thesis: presets/thesis.md
      - thesis-single: presets/thesis-single.md
      - thesis-opposite: presets/thesis-opposite.md
      - thesis-collinear: presets/thesis-collinear.md
      - cubesat-1u: presets/cubesat-1u.md
      - cubesat-3u: presets/cubesat-3u.md
      - cubesat-6u: presets/cubesat-6u.md
      - cubesat-3u-control: presets/cubesat-3u-control.md
  - Reference:
      - Scenario: reference/scenario.md
      - Command line: reference/cli.md
      - HTTP API: reference/http.md
      - Python API: reference/python.md
      - Architecture: architecture.md

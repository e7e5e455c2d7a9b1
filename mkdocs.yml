site_name: natmetric
site_description: Lagrangian continuum mechanics on a relaxing natural metric (T. Ooshida, arXiv:0804.0966)
repo_name: natmetric
docs_dir: docs
strict: true
# each scene's own page (docs/scenes/*.md) joins the user guide
hooks:
  - tools/mkdocs_hooks.py
theme:
  name: material
  features:
    - content.code.copy
    - navigation.sections
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences
  # the home page and the glossary include their sections of the README (one source)
  - pymdownx.snippets:
      base_path: [!relative $config_dir]
      check_paths: true
  - pymdownx.highlight
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            members_order: source
            heading_level: 3
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - User guide:
      - The slope (section IV): guide/slope.md
      - Results, files and figures: guide/results.md
      - Sweeps and guarantees: guide/sweeps.md
      - Reliability, bad input and faults: guide/reliability.md
      - Write your own scene: guide/scenes.md
      - Drying and cracks: guide/drying.md
      - Deposits on an incline: guide/deposits.md
      - From the rheometer to a prediction: guide/rheometry.md
      - Other scenes: guide/other-scenes.md
      - Speed and accuracy: guide/accuracy.md
      - What the derivations check: guide/verify.md
  - Gallery: gallery.md
  - Symbols and units: glossary.md
  - API reference: api.md
  - For developers: developers.md

site_name: thorax_ocp
site_description: Steady-state cycles and design of insect-thorax flapping mechanisms, on CasADi and IPOPT
docs_dir: docs
site_dir: site
strict: true
theme:
  name: material
  features: [navigation.sections, navigation.top, content.code.copy, toc.follow]
  palette: {primary: indigo}
nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Studies:
      - Orbit: study-orbit.md
      - Sweep: study-sweep.md
      - Co-design: study-codesign.md
      - Fit: study-fit.md
      - Ensemble: study-ensemble.md
      - Drive: study-drive.md
  - The model: model.md
  - Methods: methods.md
  - Accuracy: accuracy.md
  - Benchmarks: benchmarks.md
  - Shipped results: results.md
  - Problem and result files: problem-files.md
  - Architecture: architecture.md
  - API reference: api.md
hooks:
  - docs/hooks.py
exclude_docs: |
  *.py
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            members_order: source
            show_signature_annotations: true
            separate_signature: true
            filters: ["!^_"]
            heading_level: 2
markdown_extensions:
  - tables
  - admonition
  - attr_list
  - toc: {permalink: true}
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.snippets: {base_path: ["."], check_paths: true}
validation:
  nav: {omitted_files: warn, not_found: warn}
  links: {not_found: warn, anchors: warn}

# pre-commit hooks: `pre-commit install` once, then they run on every commit
# (`pre-commit run --all-files` runs them on everything). All hooks are local with their
# versions pinned here and installed from PyPI, so no repository host is needed; the ruff
# pin equals the one in uv.lock (tests/test_habits.py checks it).
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint)
        language: python
        additional_dependencies: ["ruff==0.17.7"]
        entry: ruff check --fix
        types_or: [python, pyi]
        files: ^(src|tests|benchmarks|deploy)/
      - id: ruff-format
        name: ruff (format)
        language: python
        additional_dependencies: ["ruff==0.17.7"]
        entry: ruff format
        types_or: [python, pyi]
        # only the files already formatted with ruff format (grows as files are reformatted)
        files: ^(src/saucer_edu/dashboards/|tests/(test_guard|test_state|test_exports|test_habits|test_version|test_types|widget_support)\.py$)
      - id: nbstripout
        name: nbstripout (notebooks are committed without outputs)
        language: python
        additional_dependencies: ["nbstripout==0.9.1"]
        entry: nbstripout
        types: [jupyter]
      - id: biome
        name: biome (format and lint js/ and the CSS; pinned in package-lock.json, `npm ci` first)
        language: system
        entry: node_modules/.bin/biome check --write --no-errors-on-unmatched
        files: ^(js/.*\.(js|mjs)|src/saucer_edu/static/.*\.css|biome\.json|package\.json)$
        exclude: ^js/README\.md$
      - id: view-bundle
        name: the shipped static/view.js is the bundle of js/ (rebuilt when js/ changes)
        language: system
        entry: npm run --silent build
        pass_filenames: false
        files: ^js/

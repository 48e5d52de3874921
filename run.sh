#!/usr/bin/env bash
# saucer_edu developer entry point.
#   bash run.sh app    set up (first time) and serve the Voila app on localhost
#   bash run.sh test   set up (first time) and run the whole test suite
#   bash run.sh quick  the inner loop: lint and every test not marked slow (no installs when
#                      the environment is current)
#   bash run.sh site   set up (first time) and build the course site into build/site/html
#   bash run.sh static build the static edition (no server: the physics runs in the browser) into build/static
#   bash run.sh setup  only create .venv and install exactly uv.lock (the package, every extra)
#   bash run.sh lock   re-resolve uv.lock after a change of pyproject.toml; regenerate binder/
#   bash run.sh upgrade  re-resolve everything to the newest versions, test, keep the lock if green
set -euo pipefail
cd "$(dirname "$0")"

PYTHON=${PYTHON:-python3}
VENV=${VENV:-.venv}
PORT=${PORT:-8866}

UV_VERSION=0.13.15   # the installer is pinned too (build/uv); tests check it equals uv.lock's
UV=build/uv/bin/uv
export UV_PYTHON_DOWNLOADS=never   # use this machine's Python, never download one

ensure_uv() {
  if ! "$UV" --version 2>/dev/null | grep -qF "uv $UV_VERSION"; then
    echo "Installing uv $UV_VERSION into build/uv ..."
    "$PYTHON" -m venv build/uv
    build/uv/bin/python -m pip install --quiet --disable-pip-version-check "uv==$UV_VERSION"
  fi
}

# a stamp records what the environment was installed from (the lock files' checksums), so the
# quick loop knows without asking uv or npm whether .venv and node_modules are current
ENV_STAMP="$VENV/.saucer-installed-from"
NODE_STAMP=node_modules/.saucer-installed-from

checksum() { cat "$@" | cksum; }

setup() {
  # .venv gets exactly what uv.lock says (the package editable, every extra, every transitive
  # dependency at its locked version); --frozen: the lock is used as it is, never re-resolved
  ensure_uv
  UV_PROJECT_ENVIRONMENT="$VENV" "$UV" sync --quiet --frozen --all-extras --python "$PYTHON"
  checksum uv.lock pyproject.toml > "$ENV_STAMP"
}

env_current() {
  [ -x "$VENV/bin/python" ] && [ -f "$ENV_STAMP" ] \
    && [ "$(cat "$ENV_STAMP")" = "$(checksum uv.lock pyproject.toml)" ]
}

node_current() {
  [ -f "$NODE_STAMP" ] && [ "$(cat "$NODE_STAMP")" = "$(checksum package-lock.json)" ]
}

export_binder() {
  # Binder's requirements are the lock's runtime part (the package's dependencies and the
  # `lab` extra), with hashes; tests/test_binder.py checks the file equals this export
  "$UV" export --quiet --frozen --no-dev --extra lab --no-emit-project --no-header \
    --python "$PYTHON" --output-file binder/requirements.txt
}

lock() {
  ensure_uv
  "$UV" lock --python "$PYTHON" "$@"
  export_binder
}

upgrade() {
  # newest versions the package index serves today, tested before they replace the lock
  ensure_uv
  cp uv.lock build/uv.lock.before
  cp binder/requirements.txt build/requirements.txt.before
  lock --upgrade
  # first the framework internals the app relies on (tests/adapters): when a new version
  # changed them, say which and stop, before the long suite
  if ! (setup && "$VENV/bin/python" -m pytest tests/adapters -q -p no:cacheprovider); then
    echo "" >&2
    echo "upgrade stopped: a new framework version changed internals saucer_edu relies on" >&2
    echo "(the failures above name the package, its version and the internal; the adapters" >&2
    echo "are in src/saucer_edu/adapters/). The previous lock is restored." >&2
    cp build/uv.lock.before uv.lock
    cp build/requirements.txt.before binder/requirements.txt
    setup
    return 1
  fi
  # the tests in a process of their own: `set -e` holds there (it does not inside an `if`)
  if bash ./run.sh test; then
    echo "uv.lock upgraded and tested: review 'git diff uv.lock binder/requirements.txt' and commit"
  else
    echo "tests failed with the upgraded lock: the previous lock is restored" >&2
    cp build/uv.lock.before uv.lock
    cp build/requirements.txt.before binder/requirements.txt
    setup
    return 1
  fi
}

need_debs() {
  # Debian packages of the tests: Chromium (browser tests), nginx and openssl (the reverse
  # proxy of docs/deploy.md, tests/serving/test_nginx.py)
  local missing=""
  [ -x /usr/bin/chromium ] || missing="$missing chromium"
  command -v nginx >/dev/null 2>&1 || [ -x /usr/sbin/nginx ] || missing="$missing nginx"
  command -v openssl >/dev/null 2>&1 || missing="$missing openssl"
  [ -n "$missing" ] || return 0
  echo "Installing Debian packages for the tests:$missing ..."
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  # shellcheck disable=SC2086
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing >/dev/null
}

app() {
  setup
  # the settings (voila.json), the template and the notebook ship inside the package
  # (src/saucer_edu/app); the console command serves them from there
  PORT="$PORT" exec "$VENV/bin/saucer-edu" app --port="$PORT" "$@"
}

need_node() {
  # the JavaScript tools of the tests, exactly as package-lock.json pins them: esbuild (the view's
  # bundle), Biome (lint), configurable-http-proxy (JupyterHub's proxy, tests/serving/test_hub.py),
  # MathJax (served by the course site, tests/test_site.py)
  npm ci --silent --no-audit --no-fund
  checksum package-lock.json > "$NODE_STAMP"
}

quick() {
  # the inner loop (about a minute): lint, then every test not marked slow, in one process;
  # installs only what the lock files changed since the last install (the stamps above)
  env_current || setup
  node_current || need_node
  "$VENV/bin/ruff" check src tests benchmarks deploy
  "$VENV/bin/ruff" format --check --quiet .   # the whole tree's Python (pyproject: not notebooks)
  npm run --silent lint
  "$VENV/bin/python" -m pytest -q -m "not slow and not browser" --ignore=tests/browser \
    --ignore=tests/serving "$@"
}

tests() {
  env_current || setup
  need_debs
  node_current || need_node
  "$VENV/bin/ruff" check src tests benchmarks deploy
  "$VENV/bin/ruff" format --check --quiet .   # the whole tree's Python (pyproject: not notebooks)
  npm run --silent check-bundle   # the shipped static/view.js is the bundle of js/
  npm run --silent lint
  if [ "$#" -gt 0 ]; then
    "$VENV/bin/python" -m pytest "$@"
  else
    # two processes: the serving tests (Voila servers of their own, JupyterHub, nginx, load)
    # start after everything the first run started has been stopped
    "$VENV/bin/python" -m pytest --ignore=tests/serving
    "$VENV/bin/python" -m pytest tests/serving
  fi
}

site() {
  # the lectures as a static site with executed outputs (Sphinx + MyST-NB, docs/site/; MathJax
  # from package-lock.json, served by the site); notebook runs are cached in build/site/
  setup
  need_node
  "$VENV/bin/python" docs/site/build.py "$@"
  echo "Course site built: build/site/html/index.html"
}

static() {
  # the app on one static page (js/engine computes in the browser): index.html, app.js, app.css
  node_current || need_node
  node js/build_static.mjs "$@"
}

case "${1:-}" in
  app) shift; app "$@" ;;
  test) shift; tests "$@" ;;
  quick) shift; quick "$@" ;;
  site) shift; site "$@" ;;
  static) shift; static "$@" ;;
  setup) setup ;;
  lock) shift; lock "$@" ;;
  upgrade) upgrade ;;
  *) echo "usage: bash run.sh {app|test|quick|site|static|setup|lock|upgrade}" >&2; exit 2 ;;
esac

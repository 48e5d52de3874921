#!/usr/bin/env bash
# saucer_edu developer entry point.
#   bash run.sh app    set up (first time) and serve the Voila app on localhost
#   bash run.sh test   set up (first time) and run the whole test suite
#   bash run.sh site   set up (first time) and build the course site into build/site/html
#   bash run.sh setup  only create .venv and install the package with its extras
set -euo pipefail
cd "$(dirname "$0")"

PYTHON=${PYTHON:-python3}
VENV=${VENV:-.venv}
PORT=${PORT:-8866}

UV_VERSION=0.13.15   # the installer itself is pinned too (build/uv)

setup() {
  # the environment is exactly uv.lock (app + test extras, every transitive dependency)
  if ! build/uv/bin/uv --version 2>/dev/null | grep -qF "uv $UV_VERSION"; then
    echo "Installing uv $UV_VERSION into build/uv ..."
    "$PYTHON" -m venv build/uv
    build/uv/bin/python -m pip install --quiet "uv==$UV_VERSION"
  fi
  UV_PYTHON_DOWNLOADS=never UV_PROJECT_ENVIRONMENT="$VENV" \
    build/uv/bin/uv sync --quiet --frozen --extra app --extra test --extra site --python "$PYTHON"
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
  local nb=apps/saucer.ipynb
  if [ -f "$nb" ]; then
    echo "Serving the saucer app at http://127.0.0.1:$PORT/  (Ctrl-C stops it)"
    # voila.json in this folder holds the project's settings (preheated kernels, no
    # tracebacks or sources in the browser, no template/theme override from the URL)
    export JUPYTER_PATH="$PWD/share/jupyter${JUPYTER_PATH:+:$JUPYTER_PATH}"  # the app's template
    exec "$VENV/bin/voila" "$nb" --no-browser --port="$PORT" --Voila.ip=127.0.0.1 "$@"
  else
    echo "Starting JupyterLab on notebooks/ at http://127.0.0.1:$PORT/lab"
    exec "$VENV/bin/jupyter" lab notebooks/ --no-browser --port="$PORT" --ip=127.0.0.1 "$@"
  fi
}

need_proxy() {
  # JupyterHub's proxy for tests/serving/test_hub.py, from the npm registry, kept in build/
  if [ -x build/node/node_modules/.bin/configurable-http-proxy ]; then return 0; fi
  if command -v npm >/dev/null 2>&1; then
    echo "Installing configurable-http-proxy (npm) into build/node ..."
    npm install --silent --prefix build/node configurable-http-proxy@5 --no-audit --no-fund
  fi
}

tests() {
  setup
  need_debs
  need_proxy
  need_mathjax   # tests/test_site.py builds the course site
  "$VENV/bin/ruff" check src tests benchmarks deploy
  if [ "$#" -gt 0 ]; then
    "$VENV/bin/python" -m pytest "$@"
  else
    # two processes: the serving tests (Voila servers of their own, JupyterHub, nginx, load)
    # start after everything the first run started has been stopped
    "$VENV/bin/python" -m pytest --ignore=tests/serving
    "$VENV/bin/python" -m pytest tests/serving
  fi
}

need_mathjax() {
  # MathJax for the course site, from the npm registry, kept in build/ (the site loads no CDN)
  if [ -f build/node/node_modules/mathjax/es5/tex-chtml.js ]; then return 0; fi
  echo "Installing mathjax (npm) into build/node ..."
  npm install --silent --prefix build/node mathjax@3.2.2 --no-audit --no-fund
}

site() {
  # the lectures as a static site with executed outputs (Sphinx + MyST-NB, docs/site/);
  # notebook runs are cached by content in build/site/jupyter_cache-*
  setup
  need_mathjax
  "$VENV/bin/python" docs/site/build.py "$@"
  echo "Course site built: build/site/html/index.html"
}

case "${1:-}" in
  app) shift; app "$@" ;;
  test) shift; tests "$@" ;;
  site) shift; site "$@" ;;
  setup) setup ;;
  *) echo "usage: bash run.sh {app|test|site|setup}" >&2; exit 2 ;;
esac

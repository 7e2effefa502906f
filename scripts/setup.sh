#!/usr/bin/env bash
# One-shot, idempotent set-up: system packages, a local virtual environment, the project.
# Install traps solved here (see README "Set-up notes"):
#  * pyrender 0.1.45 pins PyOpenGL==3.1.0, which cannot create an OSMesa context;
#    we install pyrender with --no-deps and list its dependencies ourselves with PyOpenGL 3.1.10.
#  * open3d needs libusb-1.0-0; we use open3d-cpu (same API, a third of the size).
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=${VENV:-.venv}
PY=${PYTHON:-python3}

need_pkgs=()
for p in libosmesa6 libusb-1.0-0 libgl1 libglu1-mesa libspatialindex-dev; do
  dpkg -s "$p" >/dev/null 2>&1 || need_pkgs+=("$p")
done
# a C compiler: `volcap kernels --build` compiles the numba kernels ahead of time
command -v cc >/dev/null 2>&1 || need_pkgs+=(gcc)
# headless browser for the `volcap view` tests (SETUP_BROWSER=0 skips it)
if [ "${SETUP_BROWSER:-1}" != 0 ] && ! command -v chromium >/dev/null 2>&1; then
  need_pkgs+=(chromium)
fi
if [ ${#need_pkgs[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ]; then
    # another set-up (or unattended-upgrades) may hold the dpkg lock: wait for it
    # rather than fail, so `make test` and `make demo` can start together
    apt_wait=(-o DPkg::Lock::Timeout=900)
    apt-get "${apt_wait[@]}" update -qq
    DEBIAN_FRONTEND=noninteractive apt-get "${apt_wait[@]}" install -y -qq "${need_pkgs[@]}"
  else
    echo "setup: please install system packages: ${need_pkgs[*]} (needs root)" >&2
    exit 1
  fi
fi

if [ ! -x "$VENV/bin/python" ]; then
  "$PY" -m venv "$VENV"
fi
stamp="$VENV/.mgdb-setup-stamp"
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ] || [ scripts/setup.sh -nt "$stamp" ]; then
  "$VENV/bin/python" -m pip install -q --upgrade pip
  # pyrender without its PyOpenGL==3.1.0 pin; its own dependencies are in pyproject.toml.
  "$VENV/bin/python" -m pip install -q --no-deps "pyrender==0.1.45"
  "$VENV/bin/python" -m pip install -q -e ".[test]"
  touch "$stamp"
fi

# The numba kernels compiled ahead of time, once per installation (about 80 s; a no-op
# when current): commands then start without importing numba (docs/performance.md).
# A failure is not fatal: numba compiles the kernels on first use instead.
"$VENV/bin/python" -m volcap.cli kernels --build --quiet \
  || echo "setup: warning: ahead-of-time kernels not built; commands start ~1 s slower" >&2

#!/usr/bin/env bash
# Installs what the build and the tests need, only when it is missing.
# Debian packages through apt-get; npm packages from programs/web/package-lock.json through `npm ci`.
# `--fuzz` (from `make fuzz`) adds clang and its runtimes for libFuzzer; `make test` and
# `make test-asan` (g++'s own ASan/UBSan) need neither.
set -euo pipefail
cd "$(dirname "$0")/../.."

fuzz=false
for arg in "$@"; do
  case "$arg" in
    --fuzz) fuzz=true ;;
    *) echo "setup: unknown option $arg" >&2; exit 2 ;;
  esac
done

debian_packages=(
  g++ cmake make pkg-config
  libboost-dev nlohmann-json3-dev libbox2d-dev libcpp-httplib-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libncurses-dev tmux
  nodejs npm chromium
  time  # GNU time: peak memory and whole-process timings in `make bench` (tools/bench/check_process.sh)
)
# clang-14 only recommends libclang-rt-14-dev, which holds libFuzzer and the sanitizer
# runtimes; --no-install-recommends would leave it out, so it is named here.
$fuzz && debian_packages+=(clang-14 libclang-rt-14-dev)

missing=()
for pkg in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
# nodejs may come from outside Debian's packages; a working node and npm is what counts.
if command -v node >/dev/null && command -v npm >/dev/null; then
  missing=("${missing[@]/nodejs}"); missing=("${missing[@]/npm}")
fi
missing=($(printf '%s\n' "${missing[@]}" | grep -v '^$' || true))

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ -f programs/web/package-lock.json ]; then
  stamp=programs/web/node_modules/.setup-stamp
  if [ ! -f "$stamp" ] || [ programs/web/package-lock.json -nt "$stamp" ]; then
    echo "setup: installing npm packages (npm ci)"
    (cd programs/web && npm ci --no-audit --no-fund --loglevel=error)
    touch "$stamp"
  fi
fi

#!/usr/bin/env bash
# Builds a read-only copy of the checkout in a build folder elsewhere and runs its install
# test: the proof that the build keeps to its tree (issue 13). Minutes of compiling: not
# part of `make test`. Run it from the checkout:
#   tools/scripts/readonly_build.sh [TARGETS...]     (default: setplay setplay-serve web_bundle)
set -euo pipefail
cd "$(dirname "$0")/../.."
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(setplay setplay-serve web_bundle)
work=$(mktemp -d)
trap 'chmod -R u+w "$work"; rm -rf "$work"' EXIT
mkdir "$work/src"
git ls-files -z | xargs -0 cp --parents -t "$work/src"
cp -r programs/web/node_modules "$work/src/programs/web/"
chmod -R a-w "$work/src"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$work/build" -j"${JOBS:-2}" --target "${targets[@]}"
tests/install_test.sh "$work/build" cmake
find "$work/src" -newer "$work/build/CMakeCache.txt" -print | sed 's/^/written into the source: /' | grep . && exit 1
echo "readonly_build: a read-only checkout built ${targets[*]} and installed"

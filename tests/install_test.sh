#!/usr/bin/env bash
# `cmake --install` into a fresh prefix gives a program that runs from anywhere: the
# installed `setplay serve` finds its web editor and its library beside itself, and no
# path of the source or build tree is compiled into the programs (issue 13).
#   tests/install_test.sh BUILD_DIR CMAKE
set -euo pipefail
build=$(cd "$1" && pwd)
cmake=$2
source_dir=$(cd "$(dirname "$0")/.." && pwd)
prefix=$(mktemp -d)
server_pid=
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null
  rm -rf "$prefix"
}
trap cleanup EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" >/dev/null
for f in bin/setplay libexec/setplay/setplay-serve share/setplay/web/index.html \
         share/setplay/web/app.js share/setplay/setplays/thesis_corner.setplay \
         share/doc/setplay/README.md share/doc/setplay/architecture.md; do
  [ -e "$prefix/$f" ] || fail "missing $prefix/$f"
done
# A sanitizer build carries its source file names for its own reports: not checked there.
for program in bin/setplay libexec/setplay/setplay-serve; do
  [ -n "${SETPLAY_SANITIZER_BUILD:-}" ] && continue
  if grep -q -a -F -e "$source_dir" -e "$build" "$prefix/$program"; then
    fail "$program has a source or build tree path compiled in"
  fi
done

# From an unrelated folder, with no option naming a folder.
cd "$prefix/share"
"$prefix/bin/setplay" check "$prefix/share/setplay/setplays/thesis_corner.setplay" >/dev/null ||
  fail "the installed setplay cannot check the installed library"
# The default scenario plays the profile's default strategy, compiled in (docs/formations.md):
# an installed preview shows formation roles with no data file to find.
# (from stdin: a file beside its scenario plays that scenario, which names no strategy)
formation_trace=$("$prefix/bin/setplay" preview - < "$prefix/share/setplay/setplays/cambada_free_kick.setplay" || true)
grep -q '"teamRole":"supporter"' <<<"$formation_trace" || fail "the installed setplay preview plays no formation"
[ -f "$prefix/share/setplay/setplays/cambada_2008.strategy.json" ] || fail "the strategy files are not installed"
banner=$(mktemp -p "$prefix")
"$prefix/bin/setplay" serve --host 127.0.0.1 --port 0 >"$banner" 2>/dev/null &
server_pid=$!
for _ in $(seq 100); do
  grep -q '^Setplay editor: ' "$banner" && break
  kill -0 "$server_pid" 2>/dev/null || fail "setplay serve exited: $(cat "$banner")"
  sleep 0.1
done
url=$(sed -n 's/^Setplay editor: //p' "$banner")
[ -n "$url" ] || fail "no banner from the installed setplay serve"
node --input-type=module -e '
const url = process.argv[1];
const auth = { headers: { Authorization: `Bearer ${new URL(url).searchParams.get("token")}` } };
const page = await fetch(url);
const html = await page.text();
if (page.status !== 200 || !html.includes("app.js")) throw new Error(`GET / gave ${page.status}`);
const app = await fetch(new URL("app.js", url));
if (app.status !== 200) throw new Error(`GET /app.js gave ${app.status}`);
const profiles = await fetch(new URL("api/profiles", url), auth);
const body = await profiles.json();
if (profiles.status !== 200 || !Array.isArray(body.profiles) || body.profiles.length === 0)
  throw new Error(`GET /api/profiles gave ${profiles.status}`);
const library = await fetch(new URL("api/library", url), auth);
const listed = JSON.stringify(await library.json());
if (library.status !== 200 || !listed.includes("thesis_corner")) throw new Error("the installed library is not served");
const stranger = await fetch(new URL("/api/library", url));
if (stranger.status !== 401) throw new Error(`GET /api/library without the token gave ${stranger.status}`);
' "$url" || fail "the installed server did not serve the page, /api/profiles and the library"
echo "install_test: $prefix/bin/setplay serve works from $(pwd)"

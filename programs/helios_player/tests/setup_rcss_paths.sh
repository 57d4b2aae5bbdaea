#!/usr/bin/env bash
# tools/scripts/setup-rcss.sh with a user's folders (docs/rcss.md, "Building"): rcssserver and
# librcsc installed already (--installed) and helios-base from a source folder
# (--helios-src) build only helios-base's player into a prefix of its own, whose rcss.env
# names them; a second run only checks; a folder that is no source or prefix is refused
# with a message (make test-rcss).
#   setup_rcss_paths.sh SOURCE_DIR STACK_PREFIX
set -euo pipefail
src="$1"
stack="$2"  # the prefix the stack was set up in: its rcss.env names where each part is
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
installed="$(sed -n 's/^RCSS_PREFIX=//p' "$stack/rcss.env")"
helios="$(sed -n 's/^HELIOS_SRC=//p' "$stack/rcss.env")"
[ -x "$installed/bin/rcssserver" ] || { echo "no rcssserver in $installed (from $stack/rcss.env)"; exit 1; }
[ -f "$helios/CMakeLists.txt" ] || { echo "no helios-base source folder $helios (from $stack/rcss.env)"; exit 1; }

prefix="$("$src/tools/scripts/setup-rcss.sh" --prefix "$out/p" --installed "$installed" --helios-src "$helios" 2>"$out/first.log")"
[ "$prefix" = "$out/p" ] || { echo "printed prefix $prefix"; exit 1; }
grep -qx "RCSS_PREFIX=$(cd "$installed" && pwd)" "$out/p/rcss.env" || { cat "$out/p/rcss.env"; exit 1; }
grep -qx "HELIOS_SRC=$(cd "$helios" && pwd)" "$out/p/rcss.env" || { cat "$out/p/rcss.env"; exit 1; }
[ -x "$out/p/build/helios-base/bin/sample_player" ]
[ ! -e "$out/p/bin/rcssserver" ] || { echo "--installed built rcssserver anyway"; exit 1; }
grep -q "building helios-base" "$out/first.log"

"$src/tools/scripts/setup-rcss.sh" --prefix "$out/p" --installed "$installed" --helios-src "$helios" >/dev/null 2>"$out/second.log"
grep -q "helios-base up to date" "$out/second.log" || { cat "$out/second.log"; exit 1; }
! grep -q "building" "$out/second.log"

mkdir -p "$out/empty"
if "$src/tools/scripts/setup-rcss.sh" --prefix "$out/q" --installed "$out/empty" 2>"$out/bad.log"; then echo "an empty prefix was taken"; exit 1; fi
grep -q "rcssserver not found (--installed)" "$out/bad.log"
if "$src/tools/scripts/setup-rcss.sh" --prefix "$out/q" --rcssserver-src "$out/empty" 2>"$out/bad2.log"; then echo "an empty source folder was taken"; exit 1; fi
grep -q "no CMakeLists.txt (not a rcssserver source folder)" "$out/bad2.log"
echo "setup-rcss.sh: --installed and --helios-src build only the player; a second run checks; bad folders refused"

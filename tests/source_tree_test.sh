#!/usr/bin/env bash
# The build and the tests write nothing into the source tree: no web bundle, no test
# artifacts, no temp files there (issue 13). Run by ctest after the build; a read-only
# checkout building in full is tools/scripts/readonly_build.sh.
#   tests/source_tree_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1
build=$(cd "$2" && pwd)
fail() { echo "source_tree_test: $*" >&2; exit 1; }
# Outputs the build used to write into the checkout, by name: whatever the VCS says.
for output in programs/web/dist test-artifacts; do
  [ ! -e "$source_dir/$output" ] || fail "$source_dir/$output exists: build outputs belong in the build tree"
done
# Any other file git ignores (and so would not show) that the build or a test wrote:
# everything ignored must be the build folder or the npm packages setup installs.
if git -C "$source_dir" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  while IFS= read -r path; do
    case "$source_dir/$path" in
      "$build"/*|"$build") continue ;;
    esac
    case "$path" in
      build/*|build-*/*|programs/web/node_modules/*) continue ;;
    esac
    fail "$path (ignored by git) was written into the source tree"
  done < <(git -C "$source_dir" status --porcelain --ignored=matching --untracked-files=all | sed -n 's/^!! //p')
fi
echo "source_tree_test: nothing written into $source_dir"

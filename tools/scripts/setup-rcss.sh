#!/usr/bin/env bash
# Builds the RoboCup 2D stack our real trials need (rcssserver, librcsc, helios-base) into
# one install prefix. Progress goes to stderr; stdout is the prefix alone.
#
# Sources, first found wins for each package:
#   --rcssserver-src DIR / --librcsc-src DIR / --helios-src DIR   a user's own checkouts
#   (or RCSSSERVER_SRC, LIBRCSC_SRC, HELIOS_SRC), else the archives in --vendor DIR
#   (SETPLAY_RCSS_VENDOR, default ../shared/vendor beside the repository), unpacked into
#   the cache, never in place (the vendor folder may be read-only).
# --installed PREFIX (SETPLAY_RCSS_INSTALLED): a prefix that already holds rcssserver and
#   librcsc; only helios-base is built (it is never installed: our agent compiles its
#   sources, so its source folder is kept in the cache).
# --prefix DIR (SETPLAY_RCSS_PREFIX, default ~/.cache/setplay-rcss): where it all goes.
#   The stamp there names the sources' fingerprints, so a second run with the same
#   sources only checks them (seconds).
# Writes PREFIX/rcss.env (RCSS_PREFIX, HELIOS_SRC, HELIOS_BIN) for cmake and the tests.
# Nothing is downloaded, apart from Debian packages that are missing (apt-get).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"

vendor="${SETPLAY_RCSS_VENDOR:-$root/../shared/vendor}"
prefix="${SETPLAY_RCSS_PREFIX:-$HOME/.cache/setplay-rcss}"
installed="${SETPLAY_RCSS_INSTALLED:-}"
server_src="${RCSSSERVER_SRC:-}"
rcsc_src="${LIBRCSC_SRC:-}"
helios_src="${HELIOS_SRC:-}"
jobs="${JOBS:-2}"

usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --vendor) vendor="$2"; shift 2 ;;
    --prefix) prefix="$2"; shift 2 ;;
    --installed) installed="$2"; shift 2 ;;
    --rcssserver-src) server_src="$2"; shift 2 ;;
    --librcsc-src) rcsc_src="$2"; shift 2 ;;
    --helios-src) helios_src="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "setup-rcss: unknown option $1" >&2; usage >&2; exit 2 ;;
  esac
done

debian_packages=(g++ make cmake flex bison libfl-dev libboost-dev libboost-system-dev zlib1g-dev)
missing=()
for pkg in "${debian_packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-rcss: installing Debian packages: ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq >&2
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

mkdir -p "$prefix/src" "$prefix/build"
prefix="$(cd "$prefix" && pwd)"

# The source folder of package $1 (archive name stem $2): a user's folder as is, else the
# vendor archive unpacked once into the cache. Echoes "folder fingerprint".
source_of() {
  local name="$1" given="$2"
  if [ -n "$given" ]; then
    [ -f "$given/CMakeLists.txt" ] || { echo "setup-rcss: $given: no CMakeLists.txt (not a $name source folder)" >&2; exit 1; }
    local dir; dir="$(cd "$given" && pwd)"
    # A user's checkout: its git commit when there is one, else its path and file times.
    local fp
    fp="$(git -C "$dir" rev-parse HEAD 2>/dev/null || find "$dir" -newer "$dir/CMakeLists.txt" -type f | wc -l)"
    echo "$dir $name-src-$fp"
    return
  fi
  local archive
  archive="$(ls "$vendor"/"$name"-*.tar.gz 2>/dev/null | head -n1 || true)"
  [ -n "$archive" ] || { echo "setup-rcss: no $name source: give --$name-src DIR (or an archive $name-*.tar.gz in $vendor)" >&2; exit 1; }
  local stem; stem="$(basename "$archive" .tar.gz)"
  local dir="$prefix/src/$stem"
  if [ ! -f "$dir/.unpacked" ]; then
    rm -rf "$dir.tmp" && mkdir -p "$dir.tmp"
    tar xzf "$archive" -C "$dir.tmp"
    rm -rf "$dir" && mv "$dir.tmp/$name" "$dir" && rm -rf "$dir.tmp"
    touch "$dir/.unpacked"
  fi
  echo "$dir $stem"
}

# Configures, builds and installs one CMake package unless its stamp already names $fp.
build_one() {
  local name="$1" dir="$2" fp="$3" target="$4"; shift 4
  local stamp="$prefix/.stamp-$name"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$fp" ]; then
    echo "setup-rcss: $name up to date ($fp)" >&2
    return
  fi
  echo "setup-rcss: building $name ($fp)" >&2
  local bdir="$prefix/build/$name"
  local log="$prefix/build/$name.log"
  mkdir -p "$bdir"
  if ! { cmake -S "$dir" -B "$bdir" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
           -DCMAKE_PREFIX_PATH="$prefix" "$@" &&
         cmake --build "$bdir" -j"$jobs" ${target:+--target "$target"} &&
         { [ "$name" = helios-base ] || cmake --install "$bdir"; }; } >"$log" 2>&1; then
    tail -n 30 "$log" >&2
    echo "setup-rcss: building $name failed; the whole log is $log" >&2
    exit 1
  fi
  echo "$fp" >"$stamp"
}

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

rcss_prefix="$prefix"
if [ -n "$installed" ]; then
  rcss_prefix="$(cd "$installed" && pwd)"
  [ -x "$rcss_prefix/bin/rcssserver" ] || { echo "setup-rcss: $rcss_prefix/bin/rcssserver not found (--installed)" >&2; exit 1; }
  [ -f "$rcss_prefix/include/rcsc/types.h" ] || { echo "setup-rcss: librcsc headers not found under $rcss_prefix/include (--installed)" >&2; exit 1; }
else
  read -r dir fp < <(source_of rcssserver "$server_src")
  build_one rcssserver "$dir" "$fp" "" "${launcher[@]}"
  read -r dir fp < <(source_of librcsc "$rcsc_src")
  # librcsc's CMakeLists never runs its netinet/in.h check (../shared/notes/rcss.md).
  build_one librcsc "$dir" "$fp" "" -DHAVE_NETINET_IN_H=1 "${launcher[@]}"
fi
read -r hdir hfp < <(source_of helios-base "$helios_src")
# Only the player: our opponents are helios-base's own sample_player.
build_one helios-base "$hdir" "$hfp-$rcss_prefix" sample_player -DLIBRCSC_INSTALL_DIR="$rcss_prefix" "${launcher[@]}"

helios_bin="$prefix/build/helios-base/bin"
[ -x "$helios_bin/sample_player" ] || { echo "setup-rcss: $helios_bin/sample_player missing after the build" >&2; exit 1; }
cat >"$prefix/rcss.env.tmp" <<EOF
RCSS_PREFIX=$rcss_prefix
HELIOS_SRC=$hdir
HELIOS_BIN=$helios_bin
EOF
mv "$prefix/rcss.env.tmp" "$prefix/rcss.env"
echo "$prefix"

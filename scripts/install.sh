#!/usr/bin/env bash
# Installs libjanus (shared and static), include/janus.h, include/janus.f90
# and a pkg-config file janus.pc under PREFIX:
#
#   scripts/install.sh PREFIX [LIBDIR]
#
# LIBDIR holds an already built libjanus.so and libjanus.a; without it the
# script runs `cargo build --release -p janus-capi` and takes target/release.
# Afterwards (PKG_CONFIG_PATH=PREFIX/lib/pkgconfig):
#   cc prog.c $(pkg-config --cflags --libs janus)                 (shared)
#   cc prog.c $(pkg-config --cflags janus) PREFIX/lib/libjanus.a \
#      $(pkg-config --libs-only-other --static janus) -lpthread -ldl -lm   (static)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 PREFIX [LIBDIR]" >&2; exit 2; }
root="$(cd "$(dirname "$0")/.." && pwd)"
prefix="$1"
libdir="${2:-}"
if [ -z "$libdir" ]; then
    (cd "$root" && cargo build --release -p janus-capi)
    libdir="$root/target/release"
fi
version="$(sed -n 's/^version = "\(.*\)"/\1/p' "$root/capi/Cargo.toml" | head -n 1)"
mkdir -p "$prefix/lib/pkgconfig" "$prefix/include"
install -m 0755 "$libdir/libjanus.so" "$prefix/lib/libjanus.so"
install -m 0644 "$libdir/libjanus.a" "$prefix/lib/libjanus.a"
install -m 0644 "$root/include/janus.h" "$root/include/janus.f90" "$prefix/include/"
cat > "$prefix/lib/pkgconfig/janus.pc" <<PC
prefix=$prefix
libdir=\${prefix}/lib
includedir=\${prefix}/include

Name: janus
Description: Janus-particle suspensions by boundary integral equations (C ABI)
Version: $version
Cflags: -I\${includedir}
Libs: -L\${libdir} -ljanus
Libs.private: -lpthread -ldl -lm
PC
echo "installed janus $version under $prefix"

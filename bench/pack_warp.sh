#!/usr/bin/env bash
# Packs Warp for a GPU machine with no package registry, in two carries: the pinned wheel
# (pyproject.toml) for CPython 3.12 / manylinux_2_28 x86-64 is downloaded to .whl/ when it
# is not there, and its files (examples left out) become one xz tarball (~100 MB against the
# wheel's 150 MB) split into .whl/site_00 and .whl/site_01.  bench/gpu_env.sh unpacks them.
# About 5 min on 2 cores.   bash bench/pack_warp.sh
set -euo pipefail
cd "$(dirname "$0")/.."
VERSION=$(sed -n 's/.*"warp-lang==\([0-9.]*\)".*/\1/p' pyproject.toml)
[ -n "$VERSION" ] || { echo "pack_warp: no pinned warp-lang==X in pyproject.toml" >&2; exit 2; }
mkdir -p .whl
grep -qx '/.whl/' .git/info/exclude 2>/dev/null || echo '/.whl/' >> .git/info/exclude
WHEEL=".whl/warp_lang-${VERSION}-py3-none-manylinux_2_28_x86_64.whl"
[ -f "$WHEEL" ] || python3 -m pip download -q --no-deps --only-binary=:all: --python-version 3.12 \
    --platform manylinux_2_28_x86_64 -d .whl "warp-lang==${VERSION}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
python3 -m zipfile -e "$WHEEL" "$TMP"
rm -rf "$TMP/warp/examples"
( cd "$TMP" && tar -cf - warp warp_lang-*.dist-info ) | xz -9e -T2 > "$TMP/site.tar.xz"
SIZE=$(stat -c %s "$TMP/site.tar.xz")
rm -f .whl/site_0*
split -b $(( (SIZE + 1) / 2 )) -d "$TMP/site.tar.xz" .whl/site_
ls -l .whl/site_0*

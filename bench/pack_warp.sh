#!/usr/bin/env bash
# Packs the pinned Warp wheel for the device in two carries instead of three: the wheel's
# files (examples left out) as one xz tarball (~99 MB against the wheel's 149 MB), split into
# .whl/site_00 and .whl/site_01.  bench/device_env.sh unpacks them to /tmp/site.  ~5 min here.
#   bash bench/pack_warp.sh          (after downloading the wheel to .whl/, see device_env.sh)
set -euo pipefail
WHEEL="$(ls .whl/warp_lang-*-manylinux_2_28_x86_64.whl | head -1)"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
python3 -m zipfile -e "$WHEEL" "$TMP"
rm -rf "$TMP/warp/examples"
( cd "$TMP" && tar -cf - warp warp_lang-*.dist-info ) | xz -9e -T2 > "$TMP/site.tar.xz"
SIZE=$(stat -c %s "$TMP/site.tar.xz")
split -b $(( (SIZE + 1) / 2 )) -d "$TMP/site.tar.xz" .whl/site_
ls -l .whl/site_0*

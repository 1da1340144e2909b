#!/usr/bin/env bash
# A 2-D piston wave flume (regular waves, damping zone, gauges) through FlumeSPH's pipeline.
# usage: run.sh [--dp DP] [--tmax T] [--device cpu|cuda] [--out DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
dp=0.02 tmax=10 device="" out=out/piston_flume
while [ $# -gt 0 ]; do
  case "$1" in
    --dp) dp="$2"; shift 2 ;;
    --tmax) tmax="$2"; shift 2 ;;
    --device) device="--device $2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n 2,3p "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1 (valid: --dp --tmax --device --out)" >&2; exit 2 ;;
  esac
done
step() { echo "== [$1] ${*:2}"; "${@:2}" || { echo "run.sh: step $1 failed" >&2; exit 1; }; }
step gencase gencase "$here/PistonFlume2D_Def.xml" "$out" --dp "$dp" --quiet
step sphsolver sphsolver "$out" --tmax "$tmax" $device --quiet
echo "run.sh: done; paddle series in $out/WavePaddle_mkb0001.csv, gauges in $out/Gauges*.csv"

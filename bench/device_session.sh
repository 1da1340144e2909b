#!/usr/bin/env bash
# The GPU measurements of bench/RESULTS.md in as few device calls as possible (each call is a
# machine start away from the next one).  Run on the device machine from the repository root
# with the Warp wheel carried (bench/device_env.sh):
#
#   bash bench/device_session.sh STAGE [STAGE ...]     results go to $OUT (or ./device_out)
#
#   bench      card, solver_bench on the perftest cases 1M, 4M, 13M (gencase), CPU-vs-CUDA
#              check first, per-phase and per-kernel times         (~5 min)
#   quick      bench and measure in about 5 min (100 timed steps per size), for a short call
#   measure    measuretool_bench: 11 x 201 points over 100 parts of 3 M particles (~2-3 min)
#   paper2     the paper's case at dp 2 mm: gencase and 0.05 s of sphsolver, the wall time
#              of 5 s extrapolated from its Run.out                (~4 min)
#   paper8     the paper's whole pipeline at dp 8 mm for 5 s (resumes a run in /tmp/srb8
#              that an earlier call on the same warm machine started; stops before the
#              call's limit and is resumed by the next paper8)
#   ranks      two MPI ranks on one GPU against one (needs .whl/mpi carried)
set -uo pipefail
OUTDIR="${OUT:-$PWD/device_out}"
mkdir -p "$OUTDIR"
source bench/device_env.sh || { echo "device_session: bench/device_env.sh failed" >&2; exit 3; }

stage_bench() {
    nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv \
        | tee "$OUTDIR/gpu.txt"
    timeout "${BENCH_TIMEOUT:-400}" python3 bench/solver_bench.py --sizes 1M,4M,13M \
        --device cuda --steps "${BENCH_STEPS:-200}" --warmup "${BENCH_WARMUP:-20}" --kernels \
        --kernel-steps "${BENCH_KERNEL_STEPS:-10}" --check 2>&1 | tee "$OUTDIR/solver_bench.txt"
}

stage_quick() {
    BENCH_TIMEOUT=200 BENCH_STEPS=100 BENCH_WARMUP=10 BENCH_KERNEL_STEPS=3 stage_bench
    MEASURE_TIMEOUT=90 stage_measure
}

stage_measure() {
    timeout "${MEASURE_TIMEOUT:-150}" python3 bench/measuretool_bench.py --dir /tmp/mtbench --generate \
        --n-particles 3000000 --parts 100 --device cuda 2>&1 | tee "$OUTDIR/measuretool_bench.txt"
    rm -rf /tmp/mtbench
}

stage_paper2() {
    gencase cases/sphere_rough_bed/case.xml /tmp/srb2 --name SphereRoughBed --dp 0.002 --quiet &&
    timeout -s TERM 240 sphsolver /tmp/srb2 --name SphereRoughBed --device cuda --tmax 0.05 \
        --tout 0.025 --quiet
    cp /tmp/srb2/Run.out "$OUTDIR/Run_dp2mm.out"
    cp /tmp/srb2/Run.json "$OUTDIR/Run_dp2mm.json" 2>/dev/null
    rm -rf /tmp/srb2/data
}

stage_paper8() {
    local resume=""
    [ -d /tmp/srb8/data ] && resume="--resume"
    # SIGTERM writes a final part, so the next call resumes from it
    timeout -s TERM 500 bash cases/sphere_rough_bed/run.sh --dp 0.008 --device cuda \
        --out /tmp/srb8 --no-iso $resume 2>&1 | tail -40 | tee "$OUTDIR/paper8_tail.txt"
    for f in Run.out report.md report_values.csv; do
        [ -f "/tmp/srb8/$f" ] && cp "/tmp/srb8/$f" "$OUTDIR/dp8mm_$f"
    done
    ls /tmp/srb8 > "$OUTDIR/dp8mm_files.txt"
}

stage_ranks() {
    timeout 300 python3 bench/solver_bench.py --numpy --sizes 1M,4M --ranks 1,2 --device cuda:0 \
        --steps 100 --warmup 10 2>&1 | tee "$OUTDIR/ranks.txt"
}

for stage in "$@"; do
    case "$stage" in
        bench|quick|measure|paper2|paper8|ranks) echo "== $stage $(date -u +%T)"; "stage_$stage" ;;
        *) echo "device_session: unknown stage '$stage' (bench, quick, measure, paper2, paper8, ranks)" >&2
           exit 2 ;;
    esac
done

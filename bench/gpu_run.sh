#!/usr/bin/env bash
# Every GPU figure of bench/RESULTS.md from one stay on a GPU machine, stage by stage.
#
#   bash bench/gpu_run.sh [--device cuda|cpu] STAGE [STAGE ...]
#
#   card     the card (nvidia-smi) and a Warp kernel on it (bench/device_check.py)
#   dsph     DualSPHysics 5.0 (its own binaries, $ORACLE_DIR, default .oracle) on the
#            perftest Spheric2Dam 01M, 04M, 13M: -symplectic -ddt:3 -cellmode:h -sv:none
#            (bench/dsph_perftest.py; DSPH_SIZES to choose); needs no Warp
#   bench    sphsolver on the same XMLs (gencase) with the CPU-vs-CUDA check, per-phase and
#            per-kernel times, memory per particle (bench/solver_bench.py)
#   inout    the paper's case at 20 mm on the CPU and on the device, particle by particle
#            (100 steps); the inlet/outlet's cost: the paper's case at 8 mm (inlet, outlet,
#            rough bed) against the same case with its <inout> block switched off
#   measure  measuretool: 11 x 201 points over 100 parts of 3 M particles
#   mdbc     mDBC's extra pass against DBC on the 2-D still-water tank (bench/mdbc_bench.py)
#   paper8   the paper's case (cases/sphere_rough_bed) at dp 8 mm for 5 s, then the tools
#            and the report; resumes the run in $GPU_RUN_WORK/paper8 left by an earlier call;
#            a failed run leaves its last part in the results
#   dsphpaper8  DualSPHysics 5.4 (GenCase 5.0 and DualSPHysics 5.4 in $ORACLE54_DIR, default
#            .oracle54) on the same case at dp 8 mm for 5 s (bench/dsph_paper.py); needs no Warp
#   paper4   the same at dp 4 mm (Table 1's coarsest), resumable over later calls
#            (PAPER4_TMAX: the simulated time to reach in this call, default 5 s)
#   paper2   dp 2 mm: gencase and 0.05 s of sphsolver, the wall time of 5 s estimated
#   flume    the wave checks' 2-D piston flume (cases/piston_flume_checks, 27 s of waves) at
#            dp 0.02 and 0.01 m, first- and second-order generation, the four runs at once
#            (small 2-D cases leave the card mostly idle), and wave_checks.py on each; a run
#            the limit stops keeps its Run.out and gauge files, and the next call continues
#            it (FLUME_RUN_LIST: the runs DP:ORDER, FLUME_TMAX: the time to reach)
#   ranks    two MPI ranks on one GPU against one (needs .whl/mpi, bench/README.md)
#   all      card dsph bench inout measure mdbc dsphpaper8 paper8 flume paper4 paper2
#
# --device cpu runs the same commands on the CPU with tiny sizes and times, writing the same
# files (tests/bench/test_gpu_run.py runs every stage so in CI).  Each stage runs under
# its own time limit (<STAGE>_LIMIT seconds) and writes as it goes, so a machine lost
# mid-run still leaves what the finished stages wrote.  Results: $OUT (the device's output
# folder) or $GPU_RUN_OUT (default ./gpu_out): gpu_run.log (everything printed),
# summary.txt (one line per stage: exit code, seconds), results.tar.gz (the stages' files,
# rebuilt after each stage).  Scratch and resumable runs: $GPU_RUN_WORK (default
# /tmp/gpu_run).  Exit code: the number of failed stages (0: all ran).
set -uo pipefail
DEVICE=cuda
if [ "${1:-}" = "--device" ]; then DEVICE=$2; shift 2; fi
IN_STAGE=""    # internal: run one stage in this process (the loop below starts one per stage)
if [ "${1:-}" = "--in-stage" ]; then IN_STAGE=$2; shift 2; set -- "$IN_STAGE"; fi
case "$DEVICE" in cuda|cpu) ;; *) echo "gpu_run: --device cuda or cpu, not '$DEVICE'" >&2; exit 2 ;; esac
[ $# -gt 0 ] || { sed -n '2,32p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
STAGES=()
for s in "$@"; do
    case "$s" in
        all) STAGES+=(card dsph bench inout measure mdbc dsphpaper8 paper8 flume paper4 paper2) ;;
        card|dsph|bench|inout|measure|mdbc|dsphpaper8|paper8|flume|paper4|paper2|ranks) STAGES+=("$s") ;;
        *) echo "gpu_run: unknown stage '$s' (card dsph bench inout measure mdbc dsphpaper8 paper8 flume paper4 paper2 ranks all)" >&2
           exit 2 ;;
    esac
done
cd "$(dirname "$0")/.."
OUTDIR=${OUT:-${GPU_RUN_OUT:-$PWD/gpu_out}}
WORK=${GPU_RUN_WORK:-/tmp/gpu_run}
ORACLE_DIR=${ORACLE_DIR:-$PWD/.oracle}
ORACLE54_DIR=${ORACLE54_DIR:-$PWD/.oracle54}
RESULTS="$WORK/results"
mkdir -p "$OUTDIR" "$RESULTS"
LOG="$OUTDIR/gpu_run.log"
# the Warp parts of this call wait for the next one (the machine keeps /tmp while warm)
mkdir -p "${WARP_PARTS:=/tmp/warp_parts}"; export WARP_PARTS
cp -n .whl/site_0* .whl/part_0* "$WARP_PARTS/" 2>/dev/null

# sizes and times: the GPU figures, or the smallest run of the same commands on the CPU
if [ "$DEVICE" = cuda ]; then
    DSPH_ARGS=(--sizes "${DSPH_SIZES:-01M,04M,13M}" --mode gpu --tmax 0.1)
    BENCH_ARGS=(--sizes 1M,4M,13M --device cuda --steps 200 --warmup 20 --kernels
                --kernel-steps 10 --check --check-reference "$PWD/.bench_cache/check_4K_100.npz")
    INOUT_DP=0.008; INOUT_ARGS=(--device cuda --steps 500 --warmup 50 --kernels --kernel-steps 10)
    INOUT_CHECK=(--device cuda --check-dp 0.02 --check-steps 100
                 --check-reference "$PWD/.bench_cache/check_paper_dp0.02_100.npz")
    MEASURE_ARGS=(--n-particles 3000000 --parts 100 --device cuda)
    MDBC_ARGS=(--dp 0.001 --warmup 20 --steps 500 --repeat 200 --device cuda)
    PAPER8_ARGS=(--dp 0.008 --tmax 5 --tout 0.05 --device cuda)
    DSPHPAPER8_ARGS=(--dp 0.008 --tmax 5 --tout 0.05 --mode gpu)
    PAPER4_ARGS=(--dp 0.004 --tmax "${PAPER4_TMAX:-5}" --tout 0.05 --device cuda)
    PAPER2=(0.002 0.05 0.025 cuda)
    read -r -a FLUME_RUNS <<< "${FLUME_RUN_LIST:-0.02:1 0.02:2 0.01:1 0.01:2}"
    FLUME_TMAX=${FLUME_TMAX:-27}; FLUME_PERIODS=10
    FLUME_PAIRS=(L2:5.653:6.359 L3:8.479:9.186 L4:11.306:12.012)
    RANKS_ARGS=(--numpy --sizes 1M,4M --ranks 1,2 --device cuda:0 --steps 100 --warmup 10)
    : "${CARD_LIMIT:=60}" "${DSPH_LIMIT:=420}" "${BENCH_LIMIT:=420}" "${MEASURE_LIMIT:=180}"
    : "${INOUT_LIMIT:=240}" "${FLUME_LIMIT:=540}" "${DSPHPAPER8_LIMIT:=300}" "${MDBC_LIMIT:=180}"
    : "${PAPER8_LIMIT:=540}" "${PAPER4_LIMIT:=540}" "${PAPER2_LIMIT:=300}" "${RANKS_LIMIT:=300}"
else
    DSPH_ARGS=(--sizes 100K --mode cpu --tmax 0.001 --dp 0.03)
    BENCH_ARGS=(--sizes 100K --device cpu --steps 1 --warmup 1 --kernels --kernel-steps 1
                --check --check-size 1K --check-steps 2
                --check-reference "$WORK/bench_cache/check_1K_2.npz")
    INOUT_DP=0.02; INOUT_ARGS=(--device cpu --steps 2 --warmup 1 --kernels --kernel-steps 1)
    INOUT_CHECK=(--device cpu --check-dp 0.02 --check-steps 2
                 --check-reference "$WORK/bench_cache/check_paper_dp0.02_2.npz")
    MEASURE_ARGS=(--n-particles 20000 --parts 2 --profiles 2 --points 11 --device cpu)
    MDBC_ARGS=(--dp 0.02 --warmup 2 --steps 3 --repeat 3 --device cpu)
    PAPER8_ARGS=(--dp 0.02 --tmax 0.01 --tout 0.005 --device cpu)
    DSPHPAPER8_ARGS=(--dp 0.02 --tmax 0.01 --tout 0.005 --mode cpu)
    PAPER4_ARGS=(--dp 0.02 --tmax "${PAPER4_TMAX:-0.02}" --tout 0.005 --device cpu)
    PAPER2=(0.02 0.002 0.001 cpu)
    read -r -a FLUME_RUNS <<< "${FLUME_RUN_LIST:-0.1:1}"
    FLUME_TMAX=${FLUME_TMAX:-10.6}; FLUME_PERIODS=2; FLUME_PAIRS=(L2:5.653:6.359)
    RANKS_ARGS=(--numpy --sizes 2K --ranks 1,2 --device cpu --steps 2 --warmup 1)
    : "${CARD_LIMIT:=120}" "${DSPH_LIMIT:=120}" "${BENCH_LIMIT:=400}" "${MEASURE_LIMIT:=300}"
    : "${INOUT_LIMIT:=300}" "${FLUME_LIMIT:=400}" "${DSPHPAPER8_LIMIT:=120}" "${MDBC_LIMIT:=300}"
    : "${PAPER8_LIMIT:=400}" "${PAPER4_LIMIT:=400}" "${PAPER2_LIMIT:=300}" "${RANKS_LIMIT:=300}"
fi

python_env() {   # Warp and the programs, once per call
    [ -n "${GPU_ENV_DONE:-}" ] && return 0
    # shellcheck source=bench/gpu_env.sh
    source bench/gpu_env.sh || return 1
    GPU_ENV_DONE=1
}

stage_card() {
    if [ "$DEVICE" = cuda ]; then
        nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv
    else
        grep -m1 "model name" /proc/cpuinfo; nproc
    fi
    python_env && "$PYTHON" bench/device_check.py --device "$DEVICE"
}

stage_dsph() {
    [ -d "$ORACLE_DIR" ] || { echo "gpu_run: no DualSPHysics binaries in $ORACLE_DIR (bench/README.md)"; return 2; }
    "${PYTHON:-python3}" bench/dsph_perftest.py --oracle "$ORACLE_DIR" "${DSPH_ARGS[@]}" \
        --work "$WORK/dsph" --bin "$WORK/dsph/bin" --results "$RESULTS/dsph" --limit "$DSPH_LIMIT"
}

stage_dsphpaper8() {
    [ -d "$ORACLE54_DIR" ] || { echo "gpu_run: no DualSPHysics 5.4 binaries in $ORACLE54_DIR (bench/README.md)"; return 2; }
    "${PYTHON:-python3}" bench/dsph_paper.py --oracle "$ORACLE54_DIR" "${DSPHPAPER8_ARGS[@]}" \
        --work "$WORK/dsphpaper8" --results "$RESULTS/dsphpaper8" --limit "$((DSPHPAPER8_LIMIT - 40))"
    local rc=$?
    rm -rf "$WORK/dsphpaper8/run/data" "$WORK/dsphpaper8/case"
    return $rc
}

stage_bench() {
    python_env && mkdir -p "$RESULTS/bench" &&
    "$PYTHON" bench/solver_bench.py "${BENCH_ARGS[@]}" | tee "$RESULTS/bench/solver_bench.txt"
}

stage_inout() {
    local dir="$RESULTS/inout" xml=cases/sphere_rough_bed/case.xml
    python_env && mkdir -p "$dir" &&
    # the paper's case (inlet/outlet, shifting) on the CPU and on the device, particle by particle
    "$PYTHON" bench/solver_bench.py --check --check-xml "$xml" "${INOUT_CHECK[@]}" --sizes "" |
        tee "$dir/check.txt" &&
    "$PYTHON" bench/solver_bench.py --xml "$xml" --dp "$INOUT_DP" "${INOUT_ARGS[@]}" \
        --json > "$dir/paper_case.json" &&
    "$PYTHON" bench/solver_bench.py --xml "$xml" --dp "$INOUT_DP" --without-inout \
        "${INOUT_ARGS[@]}" --json > "$dir/same_case_without_inout.json" &&
    "$PYTHON" - "$dir/paper_case.json" "$dir/same_case_without_inout.json" <<'EOF' | tee "$dir/inout_cost.txt"
import json, sys
sys.path.insert(0, "bench")
from solver_bench import print_kernel_table
paper, plain = (json.load(open(p))[0] for p in sys.argv[1:3])
for r in (paper, plain):
    print(f"{r['card']}: {r['case']}: {r['particles']} particles, {r['steps']} steps, "
          f"{r['ns_per_particle_step']:.2f} ns/particle-step, CUDA graph {r['cuda_graph']}")
    if r.get("phases"):    # where the inlet/outlet's time goes
        print_kernel_table(r)
print(f"inlet/outlet case / the same case without its zones: "
      f"{paper['ns_per_particle_step'] / plain['ns_per_particle_step']:.2f}x (target <= 2x)")
EOF
}

stage_measure() {
    python_env && mkdir -p "$RESULTS/measure" &&
    "$PYTHON" bench/measuretool_bench.py --dir "$WORK/mtbench" --generate "${MEASURE_ARGS[@]}" |
        tee "$RESULTS/measure/measuretool_bench.txt"
    local rc=$?
    rm -rf "$WORK/mtbench"
    return $rc
}

paper_run() {    # paper_run NAME run.sh-options...: the pipeline, resumed when a run exists
    local name=$1; shift
    local dir="$WORK/$name" resume=() rc
    python_env || return 1
    ls "$dir"/data/Part_*.h5 >/dev/null 2>&1 && resume=(--resume)
    mkdir -p "$RESULTS/$name"
    # run.sh's own process group gets the stage's SIGTERM: sphsolver writes a final part
    # and the next call resumes from it
    bash cases/sphere_rough_bed/run.sh "$@" --out "$dir" "${resume[@]}" 2>&1 | tail -n 60
    rc=${PIPESTATUS[0]}
    for f in Run.out Run.json report.md report_values.csv steps_wall.csv; do
        [ -f "$dir/$f" ] && cp "$dir/$f" "$RESULTS/$name/"
    done
    ls "$dir/data" > "$RESULTS/$name/parts.txt" 2>/dev/null
    # a failed run: its last good part, to examine (and restart) on the CPU
    [ "$rc" -ne 0 ] && [ -f "$dir/Run.json" ] && ! grep -q '"failure": null' "$dir/Run.json" &&
        cp "$(ls "$dir"/data/Part_*.h5 | tail -n 1)" "$dir"/*.xml "$dir"/*.json "$RESULTS/$name/" 2>/dev/null
    return "$rc"
}

stage_paper8() { paper_run paper8 "${PAPER8_ARGS[@]}"; }
stage_paper4() { paper_run paper4 "${PAPER4_ARGS[@]}"; }

stage_paper2() {
    local dir="$WORK/paper2"
    python_env || return 1
    rm -rf "$dir" && mkdir -p "$RESULTS/paper2" &&
    gencase cases/sphere_rough_bed/case.xml "$dir" --name SphereRoughBed --dp "${PAPER2[0]}" --quiet &&
    sphsolver "$dir" --name SphereRoughBed --device "${PAPER2[3]}" --tmax "${PAPER2[1]}" \
        --tout "${PAPER2[2]}" --quiet &&
    cp "$dir/Run.out" "$dir/Run.json" "$RESULTS/paper2/" &&
    "$PYTHON" - "$dir/Run.json" <<'EOF' | tee "$RESULTS/paper2/estimate.txt"
import json, sys
run = json.load(open(sys.argv[1]))
steps, wall, t = run["steps"], run["step_loop_wall_s"], run["time_simulated"]
print(f"{run['particles']} particles: {steps} steps to t = {t:.4f} s in {wall:.1f} s of the "
      f"step loop ({run['ns_per_particle_step']:.1f} ns/particle-step); 5 s at this rate: "
      f"{5.0 / t * steps:.0f} steps, {5.0 / t * wall / 3600:.2f} h")
EOF
    local rc=$?
    rm -rf "$dir/data"
    return $rc
}

stage_flume() {    # the runs DP:ORDER at once; each keeps its files when the limit stops it
    local run pids=() rc=0 pid
    python_env || return 1
    for run in "${FLUME_RUNS[@]}"; do
        flume_run "${run%%:*}" "${run##*:}" > "$WORK/flume_${run/:/_o}.log" 2>&1 &
        pids+=($!)
    done
    trap 'true' TERM    # a TERM ends a wait early: wait again while the runs copy their files
    for pid in "${pids[@]}"; do wait "$pid" || rc=1; done
    wait
    cat "$WORK"/flume_*.log
    return $rc
}

flume_run() {     # flume_run DP ORDER: one run of stage_flume, resumed when one was left
    local dp=$1 order=$2 xml=cases/piston_flume_checks/PistonFlumeChecks2D_Def.xml rc last
    local dir="$WORK/flume_${dp}_o${order}" res="$RESULTS/flume/dp${dp}_order${order}"
    # at the stage's limit sphsolver gets SIGTERM and writes a last part; this shell waits
    # for it and still copies its files
    trap 'true' TERM
    if [ -f "$dir/checked" ]; then
        echo "flume dp $dp order $order: run and checked by an earlier call"
        return 0
    fi
    last=$(ls "$dir"/out/data/Part_*.h5 2>/dev/null | tail -n 1)
    if [ -n "$last" ]; then
        mkdir -p "$res"
        sphsolver "$dir/out" --device "$DEVICE" --tmax "$FLUME_TMAX" --quiet --restart "$last"
    else
        rm -rf "$dir" "$res" && mkdir -p "$dir" "$res" &&
        sed "s|<waveorder value=\"1\" />|<waveorder value=\"$order\" />|" "$xml" \
            > "$dir/PistonFlumeChecks2D_Def.xml" &&
        gencase "$dir/PistonFlumeChecks2D_Def.xml" "$dir/out" --dp "$dp" --quiet || return 1
        sphsolver "$dir/out" --device "$DEVICE" --tmax "$FLUME_TMAX" --quiet
    fi
    rc=$?
    cp "$dir"/out/Run.out "$dir"/out/Run.json "$dir"/out/*.csv "$res/" 2>/dev/null
    [ "$rc" -eq 0 ] &&
    "$PYTHON" cases/piston_flume_checks/wave_checks.py "$dir/out" --height 0.05 \
        --period 1.5 --depth 0.5 --ramp 1 --periods "$FLUME_PERIODS" \
        --pairs "${FLUME_PAIRS[@]}" | tee "$res/checks.txt"
    [ "${PIPESTATUS[0]}" -eq 0 ] && [ "$rc" -eq 0 ] || rc=1
    if [ "$rc" -eq 0 ]; then
        rm -rf "$dir/out/data" && touch "$dir/checked"
    else
        # the parts stay: the next call continues the run (a longer FLUME_TMAX, or after
        # the stage's limit)
        echo "flume dp $dp order $order: sphsolver or wave_checks failed"
    fi
    return $rc
}

stage_mdbc() {
    python_env && mkdir -p "$RESULTS/mdbc" &&
    "$PYTHON" bench/mdbc_bench.py "${MDBC_ARGS[@]}" | tee "$RESULTS/mdbc/mdbc_bench.txt"
}

stage_ranks() {
    python_env && mkdir -p "$RESULTS/ranks" &&
    "$PYTHON" bench/solver_bench.py "${RANKS_ARGS[@]}" | tee "$RESULTS/ranks/ranks.txt"
}

if [ -n "$IN_STAGE" ]; then
    "stage_$IN_STAGE"
    exit $?
fi

FAILED=0
for stage in "${STAGES[@]}"; do
    limit_var="${stage^^}_LIMIT"
    echo "== $stage ($DEVICE, limit ${!limit_var} s) $(date -u +%FT%TZ)" | tee -a "$LOG"
    t0=$(date +%s)
    # the stage in a process of its own under timeout: SIGTERM at the limit reaches every
    # program it started (sphsolver then writes a final part)
    timeout -s TERM -k 30 "${!limit_var}" bash "$0" --device "$DEVICE" --in-stage "$stage" 2>&1 |
        tee -a "$LOG"
    rc=${PIPESTATUS[0]}
    [ "$rc" -eq 0 ] || FAILED=$((FAILED + 1))
    echo "$stage rc=$rc $DEVICE $(( $(date +%s) - t0 )) s" | tee -a "$OUTDIR/summary.txt" "$LOG"
    tar -czf "$OUTDIR/results.tar.gz.tmp" -C "$WORK" results &&
        mv "$OUTDIR/results.tar.gz.tmp" "$OUTDIR/results.tar.gz"
done
exit "$FAILED"

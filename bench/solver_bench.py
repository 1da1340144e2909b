"""Speed and memory of the sphsolver step (DESIGN.md: <= 150 bytes per particle on the GPU).

For each size it builds the DualSPHysics perftest case ``Spheric2Dam_<size>.xml`` with gencase
(when gencase is importable; ``--numpy`` forces the fallback) or else a numpy 3D dam break of
about that many particles (Symplectic, Wendland, artificial viscosity 0.05, DDT 3 as the
perftest XML), runs ``--warmup`` steps (kernel compilation, CUDA graph capture), then times
``--steps`` steps and prints: card, particles, steps, ns per particle-step, particle-steps/s,
steps/s, GPU memory (mempool high-water mark) and bytes per particle (solver arrays and
mempool).  Nothing is asserted.

    python bench/solver_bench.py --sizes 1M,4M,13M --device cuda --steps 200
    python bench/solver_bench.py --sizes 20K --device cpu --steps 20      # smoke test
    python bench/solver_bench.py --numpy --sizes 1M,4M,13M --kernels --check   # the GPU run

``--xml CASE.xml --dp DP``: that case (built by gencase at that dp) instead of the perftest's;
``--without-inout``: with its ``<inout>`` block switched off (the zones' particles stay
fluid); ``--coefh C``: the numpy dam break with h = C sqrt(3) dp (default 2/sqrt(3): h = 2
dp).  The inlet/outlet cost is measured so: the paper's case at 8 mm against the same case
without its zones (the same particles, h/dp, shifting, viscosity and DDT:
``bench/gpu_run.sh inout``):

    python bench/solver_bench.py --xml cases/sphere_rough_bed/case.xml --dp 0.008 --steps 200
    python bench/solver_bench.py --xml cases/sphere_rough_bed/case.xml --dp 0.008 --steps 200 --without-inout

``--kernels``: after the timed (graph) steps, ``--kernel-steps`` more steps without the graph,
timed per phase (host synchronisation around each: interaction, division (keys, radix sort,
gathers), integration, motion) and, on CUDA, per Warp kernel (``wp.timing_begin``,
device-side kernel times; the CUB radix sort is not a Warp kernel: it is the difference
between the division phase and its kernels).
``--check``: the same small numpy dam break (``--check-size``) run ``--check-steps`` steps on
the CPU and on CUDA (``--stable``, so the order inside a cell is the same); prints the largest
differences of position (in dp), velocity (relative to max |v|), density (relative to rho0)
and time; they must stay at float32 round-off (PASS below 1e-3 dp, 1e-3, 1e-5).
``--check-xml CASE.xml --check-dp DP``: the same check on that case (e.g. the paper's, with
inlet/outlet and shifting), over the particles present in both runs, the others counted.

``--ranks 1,2,4``: scaling of the MPI domain decomposition (solver/decomposition.py).  For
each size and each rank count R the bench launches itself under ``mpiexec -n R`` (found
beside the Python or on PATH, or ``--mpiexec``), times ``--steps`` steps after ``--warmup``
and prints steps/s, ns/particle-step (wall x 1e9 / (steps x particles)), the speedup over the
smallest R and the parallel efficiency (speedup / (R / R_min)); with ``--weak`` the case has
``size x R`` particles for R ranks (efficiency = steps/s relative to the smallest R).  The
ranks' devices follow ``--device``: ``cuda`` (default) -> ``cuda:(local rank % GPUs)``; an
explicit ``cuda:0`` puts every rank on that card (two ranks on one GPU:
``--ranks 1,2 --device cuda:0``).  R = 1 is the plain solver (CUDA graph on); R > 1 runs
without the graph (host MPI calls in every stage).  Run inside an MPI world it measures that
world only (``mpiexec -n 2 python bench/solver_bench.py --ranks 2 ...``).

    python bench/solver_bench.py --numpy --sizes 1M --ranks 1,2 --device cuda:0   # 2 ranks, 1 GPU
    python bench/solver_bench.py --numpy --sizes 2M --ranks 1,2,4,8               # strong scaling
    python bench/solver_bench.py --numpy --sizes 1M --ranks 1,2,4,8 --weak        # weak scaling
    python bench/solver_bench.py --numpy --sizes 20K --ranks 1,2 --device cpu --steps 20  # smoke
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PERFTEST = os.path.join(HERE, "..", "cases", "perftest")   # DualSPHysics's benchmark XMLs


def parse_size(text: str) -> int:
    text = text.strip().upper()
    mult = {"K": 1_000, "M": 1_000_000}.get(text[-1], 1)
    return int(float(text.rstrip("KM")) * mult)


def perftest_xml(size_text: str):
    t = size_text.strip().upper()
    name = {"1M": "01M", "2M": "02M", "4M": "04M", "7M": "07M", "13M": "13M",
            "100K": "100K", "200K": "200K", "400K": "400K"}.get(t)
    if name is None:
        return None
    path = os.path.join(PERFTEST, f"Spheric2Dam_{name}.xml")
    return path if os.path.exists(path) else None


def gencase_case(xml: str, workdir: str, dp=None):
    from gencase.cli import main as gencase_main
    from sphsolver.io import find_case, read_case
    out = os.path.join(workdir, os.path.splitext(os.path.basename(xml))[0])
    rc = gencase_main([xml, out, "--quiet"] + (["--dp", str(dp)] if dp else []))
    if rc != 0:
        raise RuntimeError(f"gencase failed on {xml} (exit {rc})")
    return read_case(find_case(out))


def numpy_dambreak(n_target: int, coefh: float = 2.0 / np.sqrt(3.0)):
    """A 3D dam break: water L x W x H in a tank 3.2 x W x 1.0 (SPHERIC-2-like), 3 wall layers;
    h = coefh sqrt(3) dp."""
    from sphsolver.io import CaseData, MkBlock
    L, W, H = 1.2, 1.0, 0.55
    dp = (L * W * H / n_target) ** (1.0 / 3.0)
    ax = lambda a, b: np.arange(a, b + 1e-9, dp)
    fx, fy, fz = ax(dp, L), ax(dp, W - dp), ax(dp, H)
    F = np.stack(np.meshgrid(fx, fy, fz, indexing="ij"), -1).reshape(-1, 3)
    tx, ty, tz = ax(-2 * dp, 3.22 + 2 * dp), ax(-2 * dp, W + 2 * dp), ax(-2 * dp, 1.0)
    B = np.stack(np.meshgrid(tx, ty, tz, indexing="ij"), -1).reshape(-1, 3)
    inside = ((B[:, 0] > 0.5 * dp) & (B[:, 0] < 3.22 - 0.5 * dp) & (B[:, 1] > 0.5 * dp) &
              (B[:, 1] < W - 0.5 * dp) & (B[:, 2] > 0.5 * dp))
    B = B[~inside]
    g = 9.81
    h = coefh * np.sqrt(3.0) * dp
    cs0 = 20.0 * np.sqrt(g * (F[:, 2].max() - F[:, 2].min()))
    B_ = cs0 ** 2 * 1000.0 / 7.0
    rho_f = 1000.0 * (1 + 1000.0 * g * (F[:, 2].max() - F[:, 2]) / B_) ** (1 / 7)
    pos = np.concatenate([B, F])
    nb, nf = len(B), len(F)
    particles = {"pos": pos, "vel": np.zeros((len(pos), 3), np.float32),
                 "rho": np.concatenate([np.full(nb, 1000.0), rho_f]).astype(np.float32),
                 "idp": np.arange(len(pos), dtype=np.uint32),
                 "mk": np.concatenate([np.full(nb, 10), np.full(nf, 1)]).astype(np.uint16),
                 "type": np.concatenate([np.zeros(nb), np.full(nf, 3)]).astype(np.uint8)}
    m = 1000.0 * dp ** 3
    constants = {"dim": 3, "dp": dp, "rho0": 1000.0, "gamma": 7.0, "cs0": cs0, "B": B_, "h": h,
                 "coefh": coefh, "hswl": H, "gravity": [0.0, 0.0, -g],
                 "mass_fluid": m, "mass_bound": m, "cflnumber": 0.2,
                 "pointmin": pos.min(0).tolist(), "pointmax": pos.max(0).tolist()}
    params = {"StepAlgorithm": 2, "Kernel": 2, "ViscoTreatment": 1, "Visco": 0.05,
              "DensityDT": 3, "DensityDTvalue": 0.1}
    return CaseData(name=f"numpy_dambreak_{n_target}", particles=particles, constants=constants,
                    parameters=params,
                    mk_blocks=[MkBlock(10, 0, 0, nb, mkbound=0), MkBlock(1, 3, nb, nf, mkfluid=0)])


def numpy_dambreak_of_total(n_total: int, coefh: float):
    """The numpy dam break sized so that walls and fluid together are about ``n_total``."""
    n_fluid = n_total
    for _ in range(3):          # the walls' share depends weakly on dp
        case = numpy_dambreak(n_fluid, coefh)
        n_fluid = max(1, int(n_fluid * n_total / len(case.particles["pos"])))
    return numpy_dambreak(n_fluid, coefh)


class PhaseTimer:
    """Context-manager factory for Simulation.phase_timer: synchronise, time, accumulate."""

    def __init__(self, device):
        import warp as wp
        self.wp = wp
        self.device = device
        self.total = {}

    def __call__(self, name):
        timer = self

        class _Ctx:
            def __enter__(self_inner):
                timer.wp.synchronize_device(timer.device)
                self_inner.t0 = time.perf_counter()

            def __exit__(self_inner, *exc):
                timer.wp.synchronize_device(timer.device)
                timer.total[name] = timer.total.get(name, 0.0) + time.perf_counter() - self_inner.t0
                return False
        return _Ctx()


def kernel_times(sim, dev, steps):
    """(phase seconds dict, kernel [(name, seconds, launches)] or None) over ``steps`` steps
    without the CUDA graph."""
    import warp as wp
    timer = PhaseTimer(dev)
    sim.phase_timer = timer
    try:
        for _ in range(steps):
            if sim.inout is not None:       # room for the zones' new particles
                sim.inout.reserve(sim, 1)
            sim.step()
        wp.synchronize_device(dev)
    finally:
        sim.phase_timer = None
    kernels = None
    if dev.is_cuda:
        wp.timing_begin(cuda_filter=wp.TIMING_KERNEL)
        for _ in range(steps):
            sim.step()
        res = wp.timing_end()
        agg = {}
        for r in res:
            name = r.name
            for pre in ("make_interaction.<locals>.", "make_symplectic_cor.<locals>.",
                        "make_verlet.<locals>.", "_gather_kernel.<locals>."):
                name = name.replace(pre, "")
            t, k = agg.get(name, (0.0, 0))
            agg[name] = (t + r.elapsed * 1e-3, k + 1)
        kernels = sorted(((k, t, c) for k, (t, c) in agg.items()), key=lambda x: -x[1])
    return timer.total, kernels


def print_kernel_table(r):
    n, steps = r["particles"], r["kernel_steps"]
    tot = sum(r["phases"].values())
    print(f"  phases over {steps} steps without graph (host sync around each phase; "
          f"{tot * 1e9 / (steps * n):.2f} ns/particle-step in all):")
    for name, t in sorted(r["phases"].items(), key=lambda x: -x[1]):
        print(f"    {name:28s} {t * 1e3 / steps:9.3f} ms/step {t * 1e9 / (steps * n):8.2f} "
              f"ns/particle-step {100 * t / tot:5.1f} %")
    if r.get("kernels"):
        ktot = sum(t for _, t, _ in r["kernels"])
        print(f"  Warp kernels (device time, {ktot * 1e9 / (steps * n):.2f} ns/particle-step "
              "in all; radix sort not included):")
        for name, t, cnt in r["kernels"][:16]:
            print(f"    {name[:40]:40s} {cnt // steps:3d}/step {t * 1e3 / steps:9.3f} ms/step "
                  f"{t * 1e9 / (steps * n):8.2f} ns/particle-step {100 * t / ktot:5.1f} %")


def run_counted(sim, steps, batch=64):
    """``steps`` steps in batches of at most ``batch``, as sphsolver's run loop takes them:
    the device halts a batch early (exclusion log half full, room for inlet particles), so
    between batches the host clears the halt and drops the exclusion log, and every step
    counted here was run.  Raises the failure a step recorded."""
    from sphsolver.state import I_FAIL, I_HALT, I_HALT_REASON, I_LOG_OVER, I_NLOG, I_STEP
    ctl = sim.decomp if sim.decomp is not None else sim
    first = None
    while True:
        ictl, tctl = ctl.control()
        first = int(ictl[I_STEP]) if first is None else first
        if ictl[I_FAIL]:
            sim.check_failure()
        if ictl[I_HALT]:
            ictl[I_HALT] = ictl[I_HALT_REASON] = ictl[I_NLOG] = ictl[I_LOG_OVER] = 0
            ctl.set_control(ictl, tctl)
        done = int(ictl[I_STEP]) - first
        if done >= steps:
            return
        sim.run_steps(min(batch, steps - done))


def bench_one(case, device, steps, warmup, stable, kernel_steps=0, comm=None):
    """One timed run; ``comm`` (an MPI world of > 1 ranks): decomposed over its ranks, the
    wall time is the slowest rank's and the particle count the global one."""
    import warp as wp
    from sphsolver.run import Simulation, resolved_parameters
    prm = resolved_parameters(case, {"TimeMax": 1e9, "TimeOut": 1e9})
    sim = Simulation(case, device, prm, stable=stable)
    if comm is not None:
        from sphsolver.decomposition import attach
        attach(sim, comm)
    sim.initialise()
    dev = wp.get_device(device)
    run_counted(sim, warmup)
    wp.synchronize_device(dev)
    n = sim.decomp.n() if sim.decomp is not None else sim.n()
    st0 = dict(sim.decomp.stats) if sim.decomp is not None else None
    if comm is not None:
        comm.Barrier()
    t0 = time.perf_counter()
    run_counted(sim, steps)
    wp.synchronize_device(dev)
    wall = time.perf_counter() - t0
    mpi = None
    if comm is not None:
        from mpi4py import MPI
        st = sim.decomp.stats
        mine = {"wall": wall, "exchange_s": st["exchange_s"] - st0["exchange_s"],
                "reduce_s": st["reduce_s"] - st0["reduce_s"], "mpi_s": st["mpi_s"] - st0["mpi_s"],
                "owned": sim.decomp.owned_count(), "device": str(dev), "card": dev.name}
        ranks = comm.allgather(mine)
        wall = comm.allreduce(wall, op=MPI.MAX)
        mpi = {"ranks": comm.Get_size(), "per_rank": ranks,
               "exchange_share": max(r["exchange_s"] + r["reduce_s"] for r in ranks) / wall,
               "mpi_share": max(r["mpi_s"] for r in ranks) / wall}
    ictl, tctl = sim.control()
    n = round(0.5 * (n + (sim.decomp.n() if sim.decomp is not None else sim.n())))
    mem_high = None
    if dev.is_cuda:
        try:
            mem_high = int(wp.get_mempool_used_mem_high(dev))
        except Exception:
            mem_high = None
    arrays = sim.memory_bytes()
    phases = kernels = None
    if kernel_steps > 0:
        phases, kernels = kernel_times(sim, dev, kernel_steps)
    return {"phases": phases, "kernels": kernels, "kernel_steps": kernel_steps,
            "cell_mode": sim.cell_mode,"card": dev.name, "device": str(dev), "particles": n, "steps": steps,
            "wall_s": wall, "ns_per_particle_step": wall * 1e9 / (steps * n),
            "particle_steps_per_s": steps * n / wall, "steps_per_s": steps / wall,
            "gpu_mem_high_bytes": mem_high,
            "bytes_per_particle_arrays": arrays / n,
            "bytes_per_particle_mempool": (mem_high / n) if mem_high else None,
            "step_algorithm": "symplectic" if sim.symplectic else "verlet",
            "cuda_graph": sim.use_graph, "sim_time": float(tctl[0]), "mpi": mpi}


def run_small(case, device, steps):
    """(snapshot sorted by idp, t) after ``steps`` steps of ``case`` on ``device``."""
    from sphsolver.run import Simulation, resolved_parameters
    prm = resolved_parameters(case, {"TimeMax": 1e9, "TimeOut": 1e9})
    sim = Simulation(case, device, prm, stable=True)
    sim.initialise()
    run_counted(sim, steps)
    ictl, tctl = sim.control()
    return sim.snapshot(), float(tctl[0]), int(ictl[2])


def code_fingerprint() -> str:
    """sha1 of the solver's and gencase's sources and Warp's version: a CPU reference made
    by other code is not used."""
    import hashlib
    import warp as wp
    root = os.path.join(HERE, "..")
    digest = hashlib.sha1(wp.config.version.encode())
    for pkg in ("solver", "gencase"):
        for folder, _, files in sorted(os.walk(os.path.join(root, pkg))):
            for name in sorted(f for f in files if f.endswith(".py")):
                with open(os.path.join(folder, name), "rb") as f:
                    digest.update(name.encode() + f.read())
    return digest.hexdigest()


def cpu_reference(case, steps, path=None):
    """(snapshot, t, steps) of ``case`` after ``steps`` steps on the CPU; with ``path``: read
    from that .npz when it holds the same particle count and steps and was made by the same
    code (:func:`code_fingerprint`), else computed and written there (computed once on any
    x86-64 machine with the same Warp, it spares the GPU machine the CPU run and the CPU
    kernels' compilation)."""
    if not path:
        return run_small(case, "cpu", steps)
    n = int(case.particles["pos"].shape[0])
    code = code_fingerprint()
    fields = ("idp", "pos", "vel", "rho")
    if os.path.exists(path):
        ref = np.load(path)
        if (int(ref["particles"]) == n and int(ref["steps_asked"]) == steps
                and "code" in ref.files and str(ref["code"]) == code):
            return {k: ref[k] for k in fields}, float(ref["t"]), int(ref["steps"])
    snap, t, done = run_small(case, "cpu", steps)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    np.savez_compressed(path + ".tmp.npz", particles=n, steps_asked=steps, t=t, steps=done,
                        code=code, **{k: snap[k] for k in fields})
    os.replace(path + ".tmp.npz", path)
    return snap, t, done


def device_check(case, steps, device, reference=None):
    """Max differences CPU vs ``device`` after ``steps`` steps of ``case`` (a small dam break,
    or a case XML: inlet/outlet zones create and remove particles, so the particles present
    in both runs are compared and the others counted; ``reference``: the CPU result's .npz,
    see :func:`cpu_reference`)."""
    import warp as wp
    dev = wp.get_device(device)
    if not dev.is_cuda:
        print("check: the device is the CPU, compared with itself (the check's code path only)",
              flush=True)
    t0 = time.perf_counter()
    a, ta, sa = cpu_reference(case, steps, reference)
    t_cpu = time.perf_counter() - t0
    b, tb, sb = run_small(case, str(dev), steps)
    dp = float(case.constants["dp"])
    n_cpu, n_dev = len(a["idp"]), len(b["idp"])
    common, ia, ib = np.intersect1d(a["idp"], b["idp"], assume_unique=True, return_indices=True)
    a = {k: np.asarray(a[k])[ia] for k in ("pos", "vel", "rho")}
    b = {k: np.asarray(b[k])[ib] for k in ("pos", "vel", "rho")}
    vmax = max(float(np.abs(a["vel"]).max()), 1e-30)
    res = {"particles": int(common.size), "steps": steps,
           "only_cpu": int(n_cpu - common.size), "only_dev": int(n_dev - common.size),
           "pos_dp": float(np.abs(a["pos"] - b["pos"]).max() / dp),
           "vel_rel": float(np.abs(a["vel"] - b["vel"]).max() / vmax),
           "rho_rel": float(np.abs(a["rho"].astype(np.float64) - b["rho"]).max() / 1000.0),
           "t_rel": abs(ta - tb) / max(abs(ta), 1e-30), "steps_cpu": sa, "steps_dev": sb}
    res["same_ids"] = res["only_cpu"] == 0 and res["only_dev"] == 0
    ok = (res["same_ids"] and res["pos_dp"] < 1e-3 and res["vel_rel"] < 1e-3
          and res["rho_rel"] < 1e-5)
    res["pass"] = bool(ok)
    print(f"check cpu vs {dev.name}: {res['particles']} particles in both (only on the CPU "
          f"{res['only_cpu']}, only on the device {res['only_dev']}), {steps} steps: max |dpos| "
          f"{res['pos_dp']:.2e} dp, max |dv|/max|v| {res['vel_rel']:.2e}, max |drho|/rho0 "
          f"{res['rho_rel']:.2e}, |dt|/t {res['t_rel']:.2e}  {'PASS' if ok else 'FAIL'} "
          f"({t_cpu:.0f} s the CPU reference, "
          f"{time.perf_counter() - t0 - t_cpu:.0f} s the device with its kernels' compilation)",
          flush=True)
    return res


def find_mpiexec(given=None):
    import shutil
    if given:
        return given
    here = os.path.join(os.path.dirname(sys.executable), "mpiexec")
    path = here if os.path.exists(here) else shutil.which("mpiexec")
    if not path:
        raise SystemExit("--ranks: mpiexec not found (pip install mpi4py mpich, or --mpiexec PATH)")
    return path


def mpi_child(args):
    """Inside ``mpiexec -n R``: one timed run of ``--case-file`` (rank 0 prints a JSON row)."""
    from sphsolver.cli import pick_device, quiet_warp
    from sphsolver.decomposition import mpi_world, rank_device
    from sphsolver.io import read_case
    quiet_warp()
    comm = mpi_world()
    device = pick_device(rank_device(comm, args.device) if comm is not None else args.device)
    # launched by the parent with a case file, or by the user inside a world (numpy dam
    # break of the first size, the same on every rank)
    case = read_case(args.case_file) if args.case_file else \
        numpy_dambreak(parse_size(args.sizes.split(",")[0]))
    r = bench_one(case, device, args.steps, args.warmup, args.stable, comm=comm)
    r["size"] = args.sizes.split(",")[0]
    r["ranks"] = comm.Get_size() if comm is not None else 1
    if comm is None or comm.Get_rank() == 0:
        print("BENCHROW " + json.dumps(r), flush=True)
        if not args.case_file and not args.json:
            m = r.get("mpi") or {}
            print(f"ranks {r['ranks']}: {r['particles']} particles {r['steps_per_s']:.2f} steps/s "
                  f"{r['ns_per_particle_step']:.2f} ns/particle-step, exchange "
                  f"{100 * m.get('exchange_share', 0):.1f} %", flush=True)
    return 0


def scaling(args):
    """--ranks: launch this bench under mpiexec for each size and rank count; the table."""
    from sphsolver.io import write_case
    if any(k in os.environ for k in ("PMI_SIZE", "OMPI_COMM_WORLD_SIZE", "PMIX_SIZE")):
        return mpi_child(args)        # already inside an MPI world: measure it
    ranks = sorted(int(r) for r in args.ranks.split(","))
    launcher = find_mpiexec(args.mpiexec)
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PMI_", "PMIX_", "OMPI_", "MPI_LOCAL", "HYDRA_"))}
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for size in args.sizes.split(","):
            cases = {}
            for R in ranks:
                n_target = parse_size(size) * (R if args.weak else 1)
                if n_target not in cases:
                    xml = None if (args.numpy or args.weak) else perftest_xml(size)
                    case = None
                    if xml:
                        try:
                            case = gencase_case(xml, work)
                        except Exception as exc:
                            print(f"gencase unavailable for {xml} ({exc}); numpy dam break",
                                  file=sys.stderr)
                    case = case or numpy_dambreak(n_target)
                    path = os.path.join(work, f"case_{n_target}.h5")
                    write_case(path, case)
                    cases[n_target] = path
                cmd = [launcher, "-n", str(R), sys.executable, os.path.abspath(__file__),
                       "--mpi-child", "--case-file", cases[n_target], "--steps", str(args.steps),
                       "--warmup", str(args.warmup)]
                if args.device:
                    cmd += ["--device", args.device]
                if args.stable:
                    cmd.append("--stable")
                t0 = time.perf_counter()
                res = subprocess.run(cmd, capture_output=True, text=True, env=env)
                lines = [ln for ln in res.stdout.splitlines() if ln.startswith("BENCHROW ")]
                if res.returncode != 0 or not lines:
                    print(f"ranks {R}, size {size}: failed (exit {res.returncode})\n"
                          f"{res.stderr[-3000:]}", file=sys.stderr)
                    continue
                r = json.loads(lines[-1][len("BENCHROW "):])
                r["size"], r["launch_wall_s"] = size, time.perf_counter() - t0
                rows.append(r)
                if not args.json:
                    m = r.get("mpi") or {}
                    cards = sorted({p["card"] for p in m.get("per_rank", [])}) or [r["card"]]
                    print(f"ranks {R:3d}  {r['particles']:>10d} particles  {r['steps_per_s']:9.2f} "
                          f"steps/s  {r['ns_per_particle_step']:9.2f} ns/particle-step  "
                          f"exchange {100 * m.get('exchange_share', 0):5.1f} % (MPI "
                          f"{100 * m.get('mpi_share', 0):5.1f} %)  on {', '.join(cards)}",
                          flush=True)
    table = scaling_table(rows, args.weak)
    if args.json:
        json.dump({"rows": rows, "scaling": table}, sys.stdout, indent=1)
        print()
    else:
        kind = "weak (size per rank)" if args.weak else "strong (fixed size)"
        print(f"\n{kind} scaling:")
        print("| size | ranks | particles | devices | steps/s | ns/particle-step | speedup | "
              "efficiency | exchange share |")
        print("|---|---|---|---|---|---|---|---|---|")
        for t in table:
            print(f"| {t['size']} | {t['ranks']} | {t['particles']} | {t['devices']} | "
                  f"{t['steps_per_s']:.2f} | {t['ns_per_particle_step']:.2f} | "
                  f"{t['speedup']:.2f} | {100 * t['efficiency']:.1f} % | "
                  f"{100 * t['exchange_share']:.1f} % |")
    return 0


def scaling_table(rows, weak):
    """Speedup and parallel efficiency of each row against the smallest rank count of its
    size (strong: efficiency = speedup / (R / R0); weak: efficiency = speedup)."""
    out = []
    for size in dict.fromkeys(r["size"] for r in rows):
        group = sorted((r for r in rows if r["size"] == size), key=lambda r: r["ranks"])
        base = group[0]
        for r in group:
            sp = r["steps_per_s"] / base["steps_per_s"]
            eff = sp if weak else sp / (r["ranks"] / base["ranks"])
            m = r.get("mpi") or {}
            devs = sorted({p["device"] for p in m.get("per_rank", [])}) or [r["device"]]
            out.append({"size": size, "ranks": r["ranks"], "particles": r["particles"],
                        "devices": ",".join(devs), "steps_per_s": r["steps_per_s"],
                        "ns_per_particle_step": r["ns_per_particle_step"], "speedup": sp,
                        "efficiency": eff, "exchange_share": m.get("exchange_share", 0.0),
                        "base_ranks": base["ranks"]})
    return out


def bench_cases(args, device) -> list:
    """One bench_one row per size (or the --xml case) and cell mode, printed as it comes."""
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for size in (["-"] if args.xml else args.sizes.split(",")):
            case, source = build_case(args, size, work)
            for mode in args.cellmodes.split(","):
                os.environ["FLUMESPH_CELLMODE"] = mode.strip()
                r = bench_one(case, device, args.steps, args.warmup, args.stable,
                              args.kernel_steps if args.kernels else 0)
                r["size"], r["case"] = size, source
                rows.append(r)
                if not args.json:
                    print_row(r, source)
    os.environ.pop("FLUMESPH_CELLMODE", None)
    return rows


def build_case(args, size, work):
    """(case, source name) of one bench row: --xml, the perftest XML or the numpy dam break."""
    xml = args.xml or (None if args.numpy else perftest_xml(size))
    if xml:
        try:
            case = gencase_case(xml, work, args.dp)
            name = os.path.basename(xml) + (f" dp {args.dp:g}" if args.dp else "")
            if args.without_inout and case.blocks and "inout" in case.blocks:
                inout = case.blocks["inout"]
                inout.attrib = dict(inout.attrib, active="false")
                name += " without inout"
            return case, name
        except Exception as exc:   # gencase missing or failing: fall back
            if args.xml:
                raise
            print(f"gencase unavailable for {xml} ({exc}); numpy dam break instead",
                  file=sys.stderr)
    build = numpy_dambreak_of_total if args.total else numpy_dambreak
    return build(parse_size(size), args.coefh), f"numpy coefh {args.coefh:.3g}"


def print_row(r, source):
    mem = f"{r['gpu_mem_high_bytes'] / 2**30:.2f} GiB" if r["gpu_mem_high_bytes"] else "-"
    bpp = r["bytes_per_particle_mempool"]
    print(f"{r['card']:>24s} {source:>22s} {r['particles']:>10d} particles "
          f"{r['steps']:5d} steps {r['ns_per_particle_step']:9.2f} ns/particle-step "
          f"{r['particle_steps_per_s']:10.3e} particle-steps/s "
          f"{r['steps_per_s']:8.2f} steps/s  mem {mem}  "
          f"{r['bytes_per_particle_arrays']:.1f} B/particle (arrays)"
          + (f", {bpp:.1f} B/particle (mempool)" if bpp else "")
          + f"  cells {r['cell_mode']}", flush=True)
    if r.get("phases"):
        print_kernel_table(r)
        sys.stdout.flush()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", default="1M,4M,13M")
    ap.add_argument("--device", default=None, help="cpu or cuda[:N] (default cuda if present)")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--warmup", type=int, default=20)
    ap.add_argument("--numpy", action="store_true", help="numpy dam break instead of gencase")
    ap.add_argument("--coefh", type=float, default=2.0 / np.sqrt(3.0),
                    help="the numpy dam break's h / (sqrt(3) dp) (default: h = 2 dp)")
    ap.add_argument("--total", action="store_true",
                    help="--numpy sizes count walls and fluid (default: the fluid)")
    ap.add_argument("--xml", help="time this case XML (gencase) instead of the perftest's")
    ap.add_argument("--dp", type=float, help="with --xml: the dp to build it at")
    ap.add_argument("--without-inout", action="store_true",
                    help="with --xml: the case's <inout> block switched off")
    ap.add_argument("--stable", action="store_true", help="64-bit (cell, idp) sort keys")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--kernels", action="store_true",
                    help="time each phase and each kernel (steps without the graph)")
    ap.add_argument("--kernel-steps", type=int, default=10)
    ap.add_argument("--check", action="store_true",
                    help="CPU vs CUDA on a small case first (max differences)")
    ap.add_argument("--check-size", default="4K")
    ap.add_argument("--check-steps", type=int, default=100)
    ap.add_argument("--check-xml", help="--check on this case XML (gencase) instead")
    ap.add_argument("--check-dp", type=float, help="with --check-xml: the dp to build it at")
    ap.add_argument("--check-reference", default=None,
                    help="the check's CPU result (.npz): read when it fits, else written")
    ap.add_argument("--cellmodes", default="half",
                    help="comma list of neighbour cell modes to time: half (side h, +-2 "
                         "cells; default) and/or full (side 2h, +-1)")
    ap.add_argument("--ranks", help="comma list of MPI rank counts: scaling of the domain "
                                    "decomposition (launches mpiexec -n R for each)")
    ap.add_argument("--weak", action="store_true",
                    help="with --ranks: size x R particles for R ranks (weak scaling)")
    ap.add_argument("--mpiexec", help="the MPI launcher (default: beside python, or PATH)")
    ap.add_argument("--mpi-child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--case-file", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.mpi_child:
        return mpi_child(args)
    if args.ranks:
        return scaling(args)
    from sphsolver.cli import pick_device, quiet_warp
    quiet_warp()
    device = pick_device(args.device)
    if args.check:
        if args.check_xml:
            with tempfile.TemporaryDirectory() as work:
                check_case = gencase_case(args.check_xml, work, args.check_dp)
        else:
            check_case = numpy_dambreak(parse_size(args.check_size))
        check = device_check(check_case, args.check_steps, device, args.check_reference)
        if args.json:
            print(json.dumps({"check": check}))
    rows = bench_cases(args, device) if args.sizes else []     # --sizes '': the check only
    if not args.json and rows:
        print()
        print("| case | particles | cells | ns/particle-step | steps/s | B/particle (arrays) | "
              "B/particle (mempool) | interaction ns/p-s | division ns/p-s |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in rows:
            ph = r.get("phases") or {}
            ks = max(r["kernel_steps"], 1) * r["particles"]
            fi = f"{ph['interaction'] * 1e9 / ks:.2f}" if "interaction" in ph else "-"
            fd = f"{ph['division'] * 1e9 / ks:.2f}" if "division" in ph else "-"
            bm = r["bytes_per_particle_mempool"]
            print(f"| {r['case']} {r['size']} | {r['particles']} | {r['cell_mode']} | "
                  f"{r['ns_per_particle_step']:.2f} | {r['steps_per_s']:.1f} | "
                  f"{r['bytes_per_particle_arrays']:.1f} | {f'{bm:.1f}' if bm else '-'} | {fi} | {fd} |")
    if args.json:
        json.dump(rows, sys.stdout, indent=1)
        print()
    return 0


if __name__ == "__main__":
    sys.exit(main())

# Sourced by bench/gpu_run.sh (bash): makes FlumeSPH runnable on a machine with no package
# registry.  `source bench/gpu_env.sh` from the repository root.
#
# 1. Warp: if the Python cannot import it, installs it to $FLUMESPH_PREFIX/site from the
#    carried parts (bench/README.md): the xz tarball parts .whl/site_0* (bench/pack_warp.sh),
#    or the wheel parts .whl/part_0*; parts stashed by an earlier call of the same machine in
#    $WARP_PARTS count too.
# 2. The seven programs as executables in $FLUMESPH_PREFIX/bin (put first on PATH): small
#    Python scripts that import this checkout's packages, so child shells (run.sh) and
#    mpiexec find them like pip's console scripts.
# 3. MPI (optional): the mpich and mpi4py wheels carried in .whl/mpi.
#
# Variables: PYTHON (default python3), FLUMESPH_PREFIX (default /tmp/flumesph),
# WARP_PARTS (default /tmp/warp_parts), WARP_VERSION (the pinned wheel).
WARP_VERSION=${WARP_VERSION:-1.20.1}
PYTHON=${PYTHON:-python3}
PYTHON=$(command -v "$PYTHON") || { echo "gpu_env: no Python '$PYTHON'" >&2; return 2; }
FLUMESPH_PREFIX=${FLUMESPH_PREFIX:-/tmp/flumesph}
WARP_PARTS=${WARP_PARTS:-/tmp/warp_parts}
mkdir -p "$FLUMESPH_PREFIX/bin" "$FLUMESPH_PREFIX/pkgs" "$WARP_PARTS"

gpu_env_install_warp() {
    local parts
    cp -n .whl/site_0* .whl/part_0* "$WARP_PARTS/" 2>/dev/null
    if ls "$WARP_PARTS"/site_0* >/dev/null 2>&1; then
        parts=$(ls "$WARP_PARTS"/site_0* | sort)
        echo "gpu_env: Warp from $(echo $parts | wc -w) tarball parts" >&2
        mkdir -p "$FLUMESPH_PREFIX/site"
        # shellcheck disable=SC2086
        cat $parts | "$PYTHON" -c "import sys, tarfile
tarfile.open(fileobj=sys.stdin.buffer, mode='r|xz').extractall(sys.argv[1], filter='data')" \
            "$FLUMESPH_PREFIX/site" || return 1
    elif ls "$WARP_PARTS"/part_0* >/dev/null 2>&1; then
        local wheel="/tmp/warp_lang-${WARP_VERSION}-py3-none-manylinux_2_28_x86_64.whl"
        cat $(ls "$WARP_PARTS"/part_0* | sort) > "$wheel" &&
        "$PYTHON" -m pip install -q --no-index --no-deps --no-compile \
            --target "$FLUMESPH_PREFIX/site" "$wheel" || return 1
    else
        echo "gpu_env: Warp is not importable and no parts are carried (bench/README.md)" >&2
        return 1
    fi
}

if ! PYTHONPATH="$FLUMESPH_PREFIX/site${PYTHONPATH:+:$PYTHONPATH}" "$PYTHON" -c "import warp" 2>/dev/null; then
    gpu_env_install_warp || { echo "gpu_env: Warp did not install" >&2; return 1; }
fi

for pair in sphsolver:solver gencase:gencase measuretool:tools/measuretool \
            flowtool:tools/flowtool isosurface:tools/isosurface partvtk:tools/partvtk \
            computeforces:tools/computeforces; do
    ln -sfn "$PWD/${pair#*:}" "$FLUMESPH_PREFIX/pkgs/${pair%%:*}"
    printf '#!%s\nimport sys\nfrom %s.cli import main\nsys.exit(main())\n' \
        "$PYTHON" "${pair%%:*}" > "$FLUMESPH_PREFIX/bin/${pair%%:*}"
    chmod +x "$FLUMESPH_PREFIX/bin/${pair%%:*}"
done
export PYTHON PYTHONPATH="$FLUMESPH_PREFIX/site:$FLUMESPH_PREFIX/pkgs${PYTHONPATH:+:$PYTHONPATH}"
export PATH="$FLUMESPH_PREFIX/bin:$PATH"
export PYTHONUNBUFFERED=1

if ls .whl/mpi/mpich-*.whl >/dev/null 2>&1; then
    if [ ! -x "$FLUMESPH_PREFIX/mpi/bin/mpiexec" ]; then
        "$PYTHON" -m pip install -q --no-index --no-deps --no-compile --prefix "$FLUMESPH_PREFIX/mpi" \
            --find-links .whl/mpi mpich mpi4py || echo "gpu_env: the MPI wheels did not install" >&2
    fi
    for d in "$FLUMESPH_PREFIX"/mpi/lib/python3*/site-packages; do
        [ -d "$d" ] && PYTHONPATH=$PYTHONPATH:$d
    done
    export PATH="$FLUMESPH_PREFIX/mpi/bin:$PATH" MPI4PY_LIBMPI="$FLUMESPH_PREFIX/mpi/lib/libmpi.so.12" PYTHONPATH
fi
return 0

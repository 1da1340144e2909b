# Source on the GPU machine (bash): installs the carried Warp wheel once, makes the
# project's packages importable without pip (the device has no registry) and defines the
# seven programs as shell functions.  Usage: `source bench/device_env.sh`.
WARP_VERSION=1.19.0
# Either the wheel split in three (.whl/part_0*, 50 MB each) or the installed package as an
# xz tarball split in two (.whl/site_0*, ~50 MB each, see bench/pack_warp.sh): one device
# call fewer before the machine can work.
if [ ! -d /tmp/site/warp ]; then
  if ls .whl/site_0* >/dev/null 2>&1; then
    mkdir -p /tmp/site && cat .whl/site_0* | python3 -c "import sys, tarfile
tarfile.open(fileobj=sys.stdin.buffer, mode='r|xz').extractall('/tmp/site', filter='data')" ||
      return 1
  else
    cat .whl/part_0* > /tmp/warp_lang-${WARP_VERSION}-py3-none-manylinux_2_28_x86_64.whl &&
    python3 -m pip install -q --no-index --no-deps --no-compile --target /tmp/site \
        /tmp/warp_lang-${WARP_VERSION}-py3-none-manylinux_2_28_x86_64.whl || return 1
  fi
fi
mkdir -p /tmp/pkgs
for pair in sphsolver:solver gencase:gencase measuretool:tools/measuretool flowtool:tools/flowtool \
            isosurface:tools/isosurface partvtk:tools/partvtk computeforces:tools/computeforces; do
  ln -sfn "$PWD/${pair#*:}" "/tmp/pkgs/${pair%%:*}"
done
export PYTHONPATH=/tmp/site:/tmp/pkgs WARP_CACHE_PATH=/tmp/warpcache PYTHONUNBUFFERED=1
for prog in gencase sphsolver measuretool flowtool isosurface partvtk computeforces; do
  eval "$prog() { python3 -c 'import sys; from $prog.cli import main; sys.exit(main())' \"\$@\"; }"
done
# MPI for the domain decomposition (optional): the mpich and mpi4py wheels carried in
# .whl/mpi (carry ".whl/mpi"; 18 MB, mpi4py for CPython 3.10-3.13) go to /tmp/mpi; mpiexec is
# then on PATH and mpi4py finds the wheel's libmpi through MPI4PY_LIBMPI.
if ls .whl/mpi/mpich-*.whl >/dev/null 2>&1; then
  if [ ! -x /tmp/mpi/bin/mpiexec ]; then
    python3 -m pip install -q --no-index --no-deps --no-compile --prefix /tmp/mpi \
        --find-links .whl/mpi mpich mpi4py || echo "device_env: the MPI wheels did not install" >&2
  fi
  for d in /tmp/mpi/lib/python3*/site-packages; do [ -d "$d" ] && PYTHONPATH=$PYTHONPATH:$d; done
  export PATH=/tmp/mpi/bin:$PATH MPI4PY_LIBMPI=/tmp/mpi/lib/libmpi.so.12 PYTHONPATH
fi

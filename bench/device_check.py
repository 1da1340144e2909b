"""Device check: imports Warp, runs a small kernel on the device and prints it with versions.

    python bench/device_check.py                 # cuda:0 (the GPU machine)
    python bench/device_check.py --device cpu    # the same check on Warp's CPU device

Exit 1 when the device does not work or the result is wrong.
"""

import argparse
import sys

import numpy as np
import warp as wp


@wp.kernel
def saxpy(a: float, x: wp.array(dtype=float), y: wp.array(dtype=float)):
    i = wp.tid()
    y[i] = a * x[i] + y[i]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--device", default="cuda", help="cuda, cuda:N or cpu (default cuda)")
    args = ap.parse_args(argv)
    wp.init()
    if args.device.startswith("cuda") and not wp.is_cuda_available():
        print("no CUDA device available to Warp", file=sys.stderr)
        return 1
    device = wp.get_device("cuda:0" if args.device == "cuda" else args.device)
    n = 1 << 20
    rng = np.random.default_rng(1)
    x_host = rng.random(n, dtype=np.float32)
    y_host = rng.random(n, dtype=np.float32)
    x = wp.array(x_host, dtype=float, device=device)
    y = wp.array(y_host, dtype=float, device=device)
    wp.launch(saxpy, dim=n, inputs=[2.0, x, y], device=device)
    err = float(np.max(np.abs(y.numpy() - (2.0 * x_host + y_host))))
    where = (f"sm_{device.arch}, {device.total_memory / 2**30:.1f} GiB" if device.is_cuda
             else "host")
    print(f"warp {wp.config.version}, device {device.name} ({device.alias}), {where}, "
          f"saxpy on {n} floats max error {err:.2e}")
    return 0 if err < 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Times the full ODAM detector (ResNet-50 DETR with 3D heads) on PyTorch CPU, 2 threads, random weights.

Prints the milliseconds per image of the whole forward (preprocessed image in, raw per-query outputs out) and
of its backbone alone (ResNet-50 to layer4), each the median over --repeat runs after one warm-up run.

Usage: bench_detector.py [--height 800 --width 1071 --repeat 3]   (Debian's python3-torch)
"""
import argparse
import os
import statistics
import sys
import time

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_detector_fixtures  # noqa: E402
import odam_detr  # noqa: E402
from blas_backend import loaded_blas  # noqa: E402


def median_ms(fn, repeat):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times), times


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--height", type=int, default=800)
    parser.add_argument("--width", type=int, default=1071)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    if args.height < 32 or args.width < 32 or args.repeat < 1:
        parser.error("--height and --width must be at least 32 and --repeat at least 1")
    torch.set_num_threads(2)
    generator = torch.Generator().manual_seed(0)
    img = odam_detr.preprocess(make_detector_fixtures.synthetic_image(args.height, args.width, generator))
    torch.manual_seed(0)
    model = odam_detr.build(odam_detr.FULL).eval()
    # Calibrated weights keep activations in a normal range (no denormals), as a trained model's would.
    odam_detr.randomize(model, img, generator)
    with torch.no_grad():
        model(img)  # warm-up
        total, runs = median_ms(lambda: model(img), args.repeat)
        backbone, _ = median_ms(lambda: model.backbone[0](img), args.repeat)
    print(f"PyTorch {torch.__version__} CPU, {torch.get_num_threads()} threads, {args.width}x{args.height}, "
          f"full detector (ResNet-50, 6+6 layers, 100 queries)")
    print(f"  BLAS: {loaded_blas()}")
    print("  runs (ms): " + " ".join(f"{t:.0f}" for t in runs))
    print(f"  {total:.0f} ms per image (median of {args.repeat}); backbone alone {backbone:.0f} ms, "
          f"transformer and heads about {total - backbone:.0f} ms")


if __name__ == "__main__":
    main()

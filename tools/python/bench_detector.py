#!/usr/bin/env python3
"""Times the full ODAM detector (ResNet-50 DETR with 3D heads) on PyTorch CPU, 2 threads, random weights.

Prints the milliseconds per image of the whole forward (preprocessed image in, raw per-query outputs out) and
of its backbone alone (ResNet-50 to layer4), each the median over --repeat runs after one warm-up run.
--device cuda runs it on the GPU instead (the weights are made on the CPU, then moved), synchronising
before each clock reading; the last line is then machine-readable: `pytorch_cuda_ms MEDIAN`.

Usage: bench_detector.py [--height 800 --width 1071 --repeat 3] [--device cpu|cuda]   (Debian's python3-torch)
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


def median_ms(fn, repeat, sync=lambda: None):
    times = []
    for _ in range(repeat):
        sync()
        start = time.perf_counter()
        fn()
        sync()
        times.append((time.perf_counter() - start) * 1e3)
    return statistics.median(times), times


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--height", type=int, default=800)
    parser.add_argument("--width", type=int, default=1071)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--device", choices=["cpu", "cuda"], default="cpu")
    args = parser.parse_args()
    if args.height < 32 or args.width < 32 or args.repeat < 1:
        parser.error("--height and --width must be at least 32 and --repeat at least 1")
    if args.device == "cuda" and not torch.cuda.is_available():
        sys.exit("bench_detector.py: --device cuda, but torch.cuda.is_available() is False")
    torch.set_num_threads(2)
    generator = torch.Generator().manual_seed(0)
    img = odam_detr.preprocess(make_detector_fixtures.synthetic_image(args.height, args.width, generator))
    torch.manual_seed(0)
    model = odam_detr.build(odam_detr.FULL).eval()
    # Calibrated weights keep activations in a normal range (no denormals), as a trained model's would.
    odam_detr.randomize(model, img, generator)
    sync = lambda: None  # noqa: E731
    if args.device == "cuda":
        model, img, sync = model.to("cuda"), img.to("cuda"), torch.cuda.synchronize
    with torch.no_grad():
        model(img)  # warm-up
        total, runs = median_ms(lambda: model(img), args.repeat, sync)
        backbone, _ = median_ms(lambda: model.backbone[0](img), args.repeat, sync)
    if args.device == "cuda":
        where = f"CUDA ({torch.cuda.get_device_name(0)}, CUDA {torch.version.cuda})"
    else:
        where = f"CPU, {torch.get_num_threads()} threads"
    print(f"PyTorch {torch.__version__} {where}, {args.width}x{args.height}, "
          f"full detector (ResNet-50, 6+6 layers, 100 queries)")
    if args.device == "cpu":
        print(f"  BLAS: {loaded_blas()}")
    print("  runs (ms): " + " ".join(f"{t:.0f}" for t in runs))
    print(f"  {total:.0f} ms per image (median of {args.repeat}); backbone alone {backbone:.0f} ms, "
          f"transformer and heads about {total - backbone:.0f} ms")
    if args.device == "cuda":
        print(f"pytorch_cuda_ms {total:.3f}")


if __name__ == "__main__":
    main()

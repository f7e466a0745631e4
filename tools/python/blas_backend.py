"""Which BLAS this process runs: Debian's torch takes its matrix products from libblas.so.3, which
the alternatives system points at OpenBLAS, ATLAS or the netlib reference (docs/kernels.md,
"Baselines"). Read from the libraries mapped into the process, so it is what ran, not what is
configured."""
import os


def loaded_blas():
    """'OpenBLAS (/usr/lib/.../libopenblasp-r0.3.21.so)', or 'unknown' when no BLAS is mapped."""
    found = []
    with open("/proc/self/maps") as maps:
        for line in maps:
            parts = line.split()
            if len(parts) < 6:
                continue
            real = os.path.realpath(parts[5])
            name = os.path.basename(real)
            if ("blas" in name or "atlas" in real or "mkl" in name) and real not in found:
                found.append(real)
    for real in found:
        for key, label in (("openblas", "OpenBLAS"), ("mkl", "MKL"), ("atlas", "ATLAS"), ("/blas/", "netlib reference BLAS")):
            if key in real:
                return f"{label} ({real})"
    return "unknown" if not found else f"unrecognised ({found[0]})"

"""Compare fmi2cs output CSVs of other platforms with the linux64 run.

    python3 compare.py RTOL REFERENCE.csv OTHER.csv...

Every run must have the same columns and the same time grid bit for bit
(the master is the same C source everywhere), and every output must agree
with the reference to RTOL relative to that output's largest magnitude in
the reference run: a per-value relative error means nothing for an output
that passes through zero (a_wc and v_wc at rest). Prints, per run, how
many values are bit-identical and the largest difference. Standard library
only, so it runs before the test venv exists.
"""

import csv
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def main(argv):
    rtol = float(argv[1])
    header, ref = read(argv[2])
    scale = [max(abs(r[c]) for r in ref) for c in range(len(header))]
    failed = False
    for path in argv[3:]:
        other_header, other = read(path)
        if other_header != header or len(other) != len(ref):
            print(f"{path}: {len(other)} rows of {other_header}, the reference has {len(ref)} of {header}")
            failed = True
            continue
        same = total = 0
        worst = (0.0, header[0], 0.0)
        for a, b in zip(other, ref):
            if a[0] != b[0]:
                print(f"{path}: time {a[0]!r} where the reference has {b[0]!r}")
                failed = True
                break
            for c in range(1, len(header)):
                total += 1
                same += a[c] == b[c]
                d = abs(a[c] - b[c]) / scale[c] if scale[c] > 0 else abs(a[c] - b[c])
                if d > worst[0]:
                    worst = (d, header[c], b[0])
        d, name, t = worst
        verdict = "ok" if d <= rtol else f"FAILED (> {rtol:g})"
        where = f" ({name} at t = {t:g})" if d > 0 else ""
        print(f"{path}: {same}/{total} values bit-identical to {argv[2]}; "
              f"max relative difference {d:.3g}{where} {verdict}")
        failed |= d > rtol
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

#!/usr/bin/python3
"""What fewer limit samples do to the bias/variance split: two sweeps compared.

Every method row of a sweep is split against its variant's converged limit,
rendered at --limit-samples (bench/metrics/bias_variance.h). The split
corrects for the limit's own noise under a 1/N variance model, so a cheaper
limit costs precision, not accuracy, while the model holds. This compares
two sweeps of the same rows made with different --limit-samples: it checks
that their RMSEs against the reference are the same (the same rows), then
prints, for bias_ao, stddev_ao and bias_ao_direct, |A - B| over the row's
rmse_ao, and for variance_share |A - B|, as the median, 90th percentile and
largest over the rows, with the row of the largest.

Usage: /usr/bin/python3 bench/perf/limit_samples.py DIR_A DIR_B
(each from, for example, ssaobench sweep ... --limit-samples L --oracles none)
"""
import argparse
import csv
import pathlib
import sys


def method_rows(folder):
    """{row key: row} of DIR/sweep.csv's method rows (the key: sweep.h's key columns)."""
    path = pathlib.Path(folder) / "sweep.csv"
    if not path.is_file():
        sys.exit(f"limit_samples: {path} is not a file")
    with path.open(newline="") as f:
        rows = [r for r in csv.DictReader(f) if r.get("row_kind") == "method"]
    return {(r["scene"], r["view"], r["method"], r["params"], r["samples"], r["seed"],
             r.get("accumulate", "1"), r["radius_scale"]): r for r in rows}


def limit_samples_of(rows, folder):
    counts = {r["limit_samples"] for r in rows.values()}
    if len(counts) != 1 or "" in counts:
        sys.exit(f"limit_samples: {folder}/sweep.csv: expected one limit_samples in its method "
                 f"rows, found {sorted(counts)}")
    return counts.pop()


def differences(a, b, keys, column):
    """(difference, key, value in A, value in B) of every row where both have the column."""
    out = []
    for k in keys:
        if a[k][column] == "" or b[k][column] == "":
            continue
        va, vb = float(a[k][column]), float(b[k][column])
        diff = abs(va - vb)
        if column != "variance_share":
            rmse = float(a[k]["rmse_ao"])
            diff = diff / rmse if rmse > 0 else 0.0
        out.append((diff, k, va, vb))
    return sorted(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir_a", help="a sweep folder")
    parser.add_argument("dir_b", help="a sweep folder of the same rows at another --limit-samples")
    args = parser.parse_args()
    a, b = method_rows(args.dir_a), method_rows(args.dir_b)
    keys = sorted(set(a) & set(b))
    if not keys:
        sys.exit("limit_samples: the two sweeps have no method row in common")
    changed = [k for k in keys if a[k]["rmse_ao"] != b[k]["rmse_ao"]]
    if changed:
        sys.exit(f"limit_samples: {len(changed)} rows differ in rmse_ao (first: {changed[0]}): "
                 "not the same renders")
    la, lb = limit_samples_of(a, args.dir_a), limit_samples_of(b, args.dir_b)
    print(f"# {len(keys)} method rows, limit samples {la} (A) against {lb} (B); rmse_ao the same "
          "in every row")
    print(f"{'column':15s} {'measure':22s} {'median':>8s} {'p90':>8s} {'max':>8s}  row of the max "
          "(A, B)")
    for column in ["bias_ao", "stddev_ao", "bias_ao_direct", "variance_share"]:
        d = differences(a, b, keys, column)
        if not d:
            continue
        measure = "|A - B|" if column == "variance_share" else "|A - B| / rmse_ao"
        top = d[-1]
        print(f"{column:15s} {measure:22s} {d[len(d) // 2][0]:8.4f} {d[int(0.9 * len(d))][0]:8.4f} "
              f"{top[0]:8.4f}  {'/'.join(top[1][:3])} N={top[1][4]} ({top[2]:.4g}, {top[3]:.4g})")


if __name__ == "__main__":
    main()

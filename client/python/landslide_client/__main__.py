"""python3 -m landslide_client RESULT.h5 -o PLOT.png [--martin-moyce PROBE]: plot a result."""
import argparse
import os

import numpy as np

from .results import plot_result, read_result


def main():
    ap = argparse.ArgumentParser(prog="landslide_client")
    ap.add_argument("result")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--martin-moyce", metavar="PROBE", help="overlay Martin & Moyce (1952) on this surge-front probe")
    ap.add_argument("--reference-csv", help="the Martin & Moyce CSV (tests/data/martin_moyce_1952_surge_front.csv)")
    args = ap.parse_args()
    reference = None
    if args.martin_moyce:
        a = 0.05715
        ref = np.loadtxt(args.reference_csv, delimiter=",", comments="#", skiprows=3)
        reference = {args.martin_moyce: (ref[:, 0] / np.sqrt(2 * 9.81 / a), ref[:, 1] * a, "Martin & Moyce (1952)")}
    plot_result(args.result, args.output, reference)
    r = read_result(args.result)
    for name, (t, eta, attrs) in r["gauges"].items():
        print(f"gauge {name}: max crest {attrs['max_crest']:+.4f} m, min trough {attrs['min_trough']:+.4f} m, "
              f"arrival {attrs['arrival_time']:.3f} s")
    for name, (t, v, attrs) in r["probes"].items():
        last = v[-1] if np.ndim(v) == 1 else v[-1, -1]
        print(f"probe {name}: {len(t)} samples, last {last:.5g} {attrs.get('units', '')}")
    print("plot:", os.path.abspath(args.output))


main()

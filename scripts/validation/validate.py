#!/usr/bin/env python3
"""Runs every validation case through the flexflight Python module (and the
project's CLIs where a case is CLI-only) and writes out/validation/index.html.
Exit code 1 when a case fails.

    bash scripts/setup.sh validate        (or: PYTHONPATH=build/master/python
    /usr/bin/python3 scripts/validation/validate.py --build build --out out/validation)
"""
import argparse
import os
import sys
import time
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

MODULES = ["case_rigid_body", "case_linear_theory", "case_beam", "case_flexible_missile", "case_cfd", "case_fmi",
           "case_ctest"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(os.path.dirname(os.path.dirname(HERE)), "build"))
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.dirname(HERE)), "out", "validation"))
    ap.add_argument("--only", nargs="*", help="case modules to run (default: all)")
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    sys.path.insert(0, os.path.join(build, "master", "python"))
    import report  # noqa: E402  (after the path: it imports matplotlib)

    cases, t_all, load0 = [], time.time(), os.getloadavg()[0]
    for name in args.only or MODULES:
        mod = __import__(name)
        for run in mod.cases(build):
            t0 = time.time()
            try:
                got = run(build)
                got = got if isinstance(got, list) else [got]
            except Exception:
                got = [report.Case(f"{name}: {getattr(run, '__name__', 'case')}", failure=traceback.format_exc())]
            dt = (time.time() - t0) / len(got)
            for c in got:
                c.seconds = c.seconds or dt
                cases.append(c)
                n_ok = sum(ch.passed for ch in c.checks)
                print(f"{'pass' if c.passed else 'FAIL'}  {c.title}: {n_ok}/{len(c.checks)} checks, {c.seconds:.1f} s",
                      flush=True)
                for ch in c.checks:
                    if not ch.passed:
                        print(f"      FAILED {ch.quantity}: value {ch.value}, reference {ch.ref_value}, "
                              f"error {ch.error}, tolerance {ch.tolerance}", flush=True)
                if c.failure:
                    print(c.failure, flush=True)
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "index.html")
    header = (f"Build {build}; {os.cpu_count()} cores; load average before the run "
              f"{load0:.2f}; total wall time {time.time() - t_all:.0f} s. Every reference is "
              "computed in scripts/validation/ (closed forms, conservation laws, ODEs integrated there, the "
              "paper's findings as orderings) or, for the C++ validation tests at the end, in those tests; "
              "none is copied from a run.")
    report.write_html(path, cases, header)
    ok = all(c.passed for c in cases)
    print(f"{'all cases pass' if ok else 'SOME CASES FAIL'}: {path} ({time.time() - t_all:.0f} s)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

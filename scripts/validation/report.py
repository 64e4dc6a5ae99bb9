"""The validation report: cases of checks (quantity, reference and its source,
value, error, tolerance, verdict) and figures, written as one HTML page with
the plots inline."""
import base64
import html
import io
import math
import time
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@dataclass
class Check:
    quantity: str
    reference: str      # what the reference is and where it comes from
    ref_value: str
    value: str
    error: str
    tolerance: str
    passed: bool


def fmt(x, unit=""):
    if isinstance(x, str):
        return x
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "–"
    s = f"{x:.6g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.4e}"
    return f"{s} {unit}".strip()


@dataclass
class Case:
    title: str
    what: str = ""
    checks: list = field(default_factory=list)
    figures: list = field(default_factory=list)   # (base64 png, caption)
    notes: list = field(default_factory=list)
    failure: str = ""   # an exception while running the case
    seconds: float = 0.0

    def near(self, quantity, value, ref, tol, reference, unit="", relative=True):
        """|value - ref| (/|ref| when relative) <= tol."""
        err = abs(value - ref) / abs(ref) if relative else abs(value - ref)
        ok = bool(err <= tol) and math.isfinite(err)
        self.checks.append(Check(quantity, reference, fmt(ref, unit), fmt(value, unit),
                                 f"{err:.3e}" + (" (rel.)" if relative else f" {unit}".rstrip()),
                                 f"{tol:.3g}" + (" (rel.)" if relative else f" {unit}".rstrip()), ok))
        return ok

    def below(self, quantity, value, bound, reference, unit=""):
        """value <= bound (an error measure against a conservation law, ...)."""
        ok = bool(value <= bound) and math.isfinite(value)
        self.checks.append(Check(quantity, reference, "0", fmt(value, unit), fmt(value, unit),
                                 f"≤ {bound:.3g} {unit}".rstrip(), ok))
        return ok

    def greater(self, quantity, value, other, reference, unit="", what_other=""):
        """value > other (a finding: an ordering)."""
        ok = bool(value > other)
        self.checks.append(Check(quantity, reference, f"> {fmt(other, unit)} {what_other}".strip(),
                                 fmt(value, unit), fmt(value - other, unit), "> 0", ok))
        return ok

    def figure(self, fig, caption):
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=80, bbox_inches="tight")
        plt.close(fig)
        self.figures.append((base64.b64encode(buf.getvalue()).decode(), caption))

    @property
    def passed(self):
        return not self.failure and bool(self.checks) and all(c.passed for c in self.checks)


STYLE = """
body { font-family: sans-serif; margin: 1.5em; max-width: 1200px; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #eee; }
td.num { font-family: monospace; white-space: nowrap; }
.pass { background: #d9f2d9; font-weight: bold; }
.fail { background: #f7d0d0; font-weight: bold; }
figure { display: inline-block; margin: 0.3em 1em 0.3em 0; }
figcaption { font-size: 0.85em; max-width: 480px; }
pre { background: #f7f0f0; padding: 0.5em; overflow-x: auto; }
"""


def write_html(path, cases, header):
    total = sum(len(c.checks) for c in cases)
    ok = sum(sum(ch.passed for ch in c.checks) for c in cases)
    all_ok = all(c.passed for c in cases)
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>flexflight validation</title>"
           f"<style>{STYLE}</style></head><body>",
           "<h1>flexflight validation report</h1>",
           f"<p>{html.escape(header)}</p>",
           f"<p class='{'pass' if all_ok else 'fail'}'>{'ALL CASES PASS' if all_ok else 'SOME CASES FAIL'}:"
           f" {ok} of {total} checks pass in {len(cases)} cases.</p>",
           "<table><tr><th>case</th><th>checks passed</th><th>wall time</th><th>verdict</th></tr>"]
    for i, c in enumerate(cases):
        out.append(f"<tr><td><a href='#c{i}'>{html.escape(c.title)}</a></td>"
                   f"<td class='num'>{sum(ch.passed for ch in c.checks)} / {len(c.checks)}</td>"
                   f"<td class='num'>{c.seconds:.2f} s</td>"
                   f"<td class='{'pass' if c.passed else 'fail'}'>{'pass' if c.passed else 'FAIL'}</td></tr>")
    out.append("</table>")
    for i, c in enumerate(cases):
        out.append(f"<h2 id='c{i}'>{html.escape(c.title)} "
                   f"<span class='{'pass' if c.passed else 'fail'}'>{'pass' if c.passed else 'FAIL'}</span></h2>")
        if c.what:
            out.append(f"<p>{html.escape(c.what)}</p>")
        if c.checks:
            out.append("<table><tr><th>quantity</th><th>reference (source)</th><th>reference</th>"
                       "<th>value</th><th>error</th><th>tolerance</th><th></th></tr>")
            for ch in c.checks:
                out.append(f"<tr><td>{html.escape(ch.quantity)}</td><td>{html.escape(ch.reference)}</td>"
                           f"<td class='num'>{html.escape(ch.ref_value)}</td>"
                           f"<td class='num'>{html.escape(ch.value)}</td>"
                           f"<td class='num'>{html.escape(ch.error)}</td>"
                           f"<td class='num'>{html.escape(ch.tolerance)}</td>"
                           f"<td class='{'pass' if ch.passed else 'fail'}'>{'pass' if ch.passed else 'FAIL'}</td></tr>")
            out.append("</table>")
        for n in c.notes:
            out.append(f"<p>{html.escape(n)}</p>")
        if c.failure:
            out.append(f"<pre>{html.escape(c.failure)}</pre>")
        for png, caption in c.figures:
            out.append(f"<figure><img src='data:image/png;base64,{png}'>"
                       f"<figcaption>{html.escape(caption)}</figcaption></figure>")
    out.append(f"<p>Written {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}.</p></body></html>")
    with open(path, "w") as f:
        f.write("\n".join(out))

"""The report page's numbers and tables: one rule for how a number is printed, and the code
record as a small table instead of raw JSON."""
import html
import math

SIGNIFICANT = 4


def number(x, digits=SIGNIFICANT):
    """A number at the precision a reader needs: `digits` significant digits, scientific
    notation outside 1e-3..1e5; integers as they are; None as a dash."""
    if x is None:
        return "-"
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int):
        return str(x)
    if not isinstance(x, float):
        return html.escape(str(x))
    if not math.isfinite(x):
        return str(x)
    if x == 0:
        return "0"
    if 1e-3 <= abs(x) < 1e5:
        return f"{x:.{digits}g}"
    mantissa, exponent = f"{x:.{digits - 1}e}".split("e")
    return f"{mantissa}&times;10<sup>{int(exponent)}</sup>"


def _flatten(record, prefix=""):
    for k, v in record.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            yield from _flatten(v, name + " ")
        else:
            yield name, v


CODE_NAMES = {"name": "program", "version": "version", "git": "git revision", "build march": "built for (-march)",
              "build vector_options": "vector options", "build compiler": "compiler", "run threads": "threads",
              "run threads_from": "threads chosen by", "run wait_policy": "thread wait policy", "run team": "thread team"}


def code_table(code):
    """The code record of results.json (program, version, git revision, build, run) as a
    two-column table; empty fields are left out."""
    if not isinstance(code, dict) or not code:
        return "<p>No code record in results.json.</p>"
    order = list(CODE_NAMES)
    fields = sorted(((k, v) for k, v in _flatten(code) if v not in ("", None)),
                    key=lambda kv: order.index(kv[0]) if kv[0] in order else len(order))
    rows = [(CODE_NAMES.get(k, k.replace("_", " ")), v) for k, v in fields]
    body = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(str(v))}</td></tr>" for k, v in rows)
    return f"<table class='code'>{body}</table>"

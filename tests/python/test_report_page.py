"""The report's rules for numbers, the code record's table and the 3-D view's choice of frames."""
from dustagg.report import page, viewer


def test_numbers_at_four_significant_digits():
    assert page.number(81.30460469729302) == "81.3"          # the disk table printed all 16 digits
    assert page.number(0.123456) == "0.1235"
    assert page.number(1.7291e6) == "1.729&times;10<sup>6</sup>"
    assert page.number(3.1261e-5) == "3.126&times;10<sup>-5</sup>"
    assert page.number(12) == "12" and page.number(None) == "-" and page.number(0.0) == "0"


def test_code_record_is_a_table_in_a_fixed_order():
    code = {"name": "dustagg", "version": "0.1.0", "git": "abc123", "build": {"march": "x86-64-v3", "compiler": "12.2.0",
            "vector_options": ""}, "run": {"threads": 2}}
    t = page.code_table(code)
    assert "{" not in t and "vector options" not in t          # no raw JSON; empty fields left out
    order = [t.index(x) for x in ("program", "version", "git revision", "built for", "compiler", "threads")]
    assert order == sorted(order), t


def test_frames_thinned_keep_the_named_snapshots():
    times = {f"step_{i:09d}": float(i) for i in range(1, 200)}
    times.update(initial=0.0, max_compression=57.5, final=200.0)
    names = viewer.chosen_frames(times, 10)
    assert len(names) == 10 and {"initial", "max_compression", "final"} <= set(names)
    assert names == sorted(names, key=times.get)
    assert viewer.chosen_frames({"initial": 0.0, "max_compression": 1.0, "final": 1.0}) == ["initial", "max_compression", "final"]

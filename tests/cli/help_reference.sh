#!/usr/bin/env bash
# The reference pages docs/reference/commands.md and study-keys.md are what `dustagg help
# --markdown` prints from the code's own tables (CLI11's option tables, the study reader's
# study_keys()): a committed page that differs fails here (regenerate with `make reference`).
# The generator itself is checked against what it documents: every subcommand of `dustagg --help`
# has a section, and every key the shipped study files use is in the study-key page.
set -euo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }

for topic in commands study-keys; do
  "$bin" help --markdown "$topic" >"$w/$topic.md"
  if ! diff -u "$src/docs/reference/$topic.md" "$w/$topic.md" >"$w/$topic.diff"; then
    note "docs/reference/$topic.md differs from \`dustagg help --markdown $topic\` (run \`make reference\`):"
    head -40 "$w/$topic.diff"
  fi
done

# Every top-level subcommand listed by --help has its section, with at least its --help-less options.
subs=$("$bin" --help | awk '/^Subcommands:/ {on = 1; next} on && NF {print $1}')
[[ -n $subs ]] || note "no subcommands parsed from dustagg --help"
for s in $subs; do
  grep -q "^## dustagg $s\$" "$w/commands.md" || note "commands page has no section for '$s'"
done
grep -q '^| `--velocity` (required) | FLOAT' "$w/commands.md" || note "commands page lacks collide's --velocity row"

# Every table.key of the shipped study files is documented.
/usr/bin/python3 - "$w/study-keys.md" "$src"/studies/*.toml <<'PY' || fail=1
import sys, tomllib, re
page = open(sys.argv[1]).read()
documented = set()
table = None
for line in page.splitlines():
    m = re.match(r"^## \[(\w+)\]", line)
    if m: table = m.group(1); continue
    m = re.match(r"^\| `([^`]+)` \|", line)
    if m and table: documented.add((table, m.group(1)))
bad = 0
for path in sys.argv[2:]:
    doc = tomllib.load(open(path, "rb"))
    if "study" not in doc: continue  # a disk file, not a study
    for table, body in doc.items():
        if table in ("material", "variants"):
            if not any(t == table for t, _ in documented): print(f"FAIL: [{table}] undocumented ({path})"); bad = 1
            continue
        for key in body:
            if (table, key) not in documented:
                print(f"FAIL: {path}: [{table}] {key} is not in the study-key page"); bad = 1
sys.exit(bad)
PY

# A key the table does not list is refused by the reader (the table is what the reader accepts).
cat >"$w/s.toml" <<'TOML'
[study]
name = "x"
[grid]
filling_factors = [0.5]
[grid.radii_r1]
"0.5" = [5]
[collision]
dtt = 0.1
TOML
set +e; "$bin" study run "$w/s.toml" -o "$w/out" 2>"$w/err"; rc=$?; set -e
[[ $rc -eq 2 ]] && grep -q "unknown key 'dtt'.*did you mean 'dt'" "$w/err" || note "unknown study key: rc $rc, $(cat "$w/err")"

[[ $fail -eq 0 ]] && echo "reference pages match the code"
exit $fail

#!/usr/bin/env bash
# Fault injection (issue 17, docs/reliability.md): a study killed with SIGKILL (its whole process
# group, as a node failure would) in four of its tasks, one after another, then resumed, gives the
# results of an uninterrupted run with no lost, duplicated or corrupt rows; a full disk (a file
# size limit) gives one clear error and leaves every earlier output intact; a damaged checkpoint is
# refused and the run continues from the previous one or starts over, saying so, to the same bits.
set -uo pipefail
bin=$1; src=$2
w=$(mktemp -d); trap 'rm -rf "$w"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }
data_block() { /usr/bin/python3 - "$1" <<'PY'
import hashlib, struct, sys
raw = open(sys.argv[1], "rb").read(); n = struct.unpack_from("<Q", raw, 18)[0]
print(hashlib.sha256(raw[26 + n:]).hexdigest())
PY
}

# --- SIGKILL of a study ------------------------------------------------------------------------
sed -e 's/^samples = 2/samples = 1/' -e 's/^velocities_m_per_s = .*/velocities_m_per_s = [2.0, 12.0]/' \
    -e 's/^"0.5" = .*/"0.5" = [5]/' -e 's/^name = "tiny"/name = "kill"/' "$src/studies/tiny.toml" >"$w/kill.toml"
physics() { cut -d, -f1-14 "$1/results.csv"; }
"$bin" study run "$w/kill.toml" -o "$w/straight" --jobs 1 -q >"$w/straight.log" 2>&1 || { echo "FAIL: study run: $(tail -3 "$w/straight.log")"; exit 1; }
# Where the kills land is decided by the study's own events, not by a clock: attempt k is killed as
# soon as its study starts task k + 1 (the runner opens the task's log), so the four kills land in
# four different tasks (compress, sphere, and both collisions; bcca done before the first), on a
# fast machine as on a slow one. Each attempt resumes what the previous one left.
tasks_started() { compgen -G "$w/killed/logs/*.log" | wc -l; }
kills=0
for k in 1 2 3 4; do
  setsid "$bin" study run "$w/kill.toml" -o "$w/killed" --jobs 1 -q >>"$w/killed.log" 2>&1 & pid=$!
  until [[ $(tasks_started) -gt $k ]]; do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
  if kill -0 $pid 2>/dev/null; then kill -KILL -- -$pid 2>/dev/null; kills=$((kills + 1)); fi
  wait $pid 2>/dev/null
done
"$bin" study run "$w/kill.toml" -o "$w/killed" --jobs 1 -q >>"$w/killed.log" 2>&1 || note "study resume after SIGKILL failed: $(tail -3 "$w/killed.log")"
[[ $kills -eq 4 ]] || note "only $kills of 4 runs were still going when killed: the check did not interrupt the study"
diff <(physics "$w/straight") <(physics "$w/killed") >/dev/null || note "study killed $kills times and resumed differs from the uninterrupted run"
rows=$(sqlite3 "$w/killed/results.sqlite" 'SELECT COUNT(*) FROM collisions')
distinct=$(sqlite3 "$w/killed/results.sqlite" 'SELECT COUNT(*) FROM (SELECT DISTINCT phi, radius_r1, v_m_per_s, sample FROM collisions)')
[[ $rows -eq 2 && $distinct -eq 2 ]] || note "killed study: $rows rows ($distinct distinct), want 2"
# Every file under a final name is whole (a killed writer leaves at most NAME.tmp.PID behind).
while IFS= read -r f; do
  "$bin" info "$f" >/dev/null 2>&1 || note "killed study: $f does not read: $("$bin" info "$f" 2>&1)"
done < <(find "$w/killed" -name '*.agg')

# --- a full disk: a file-size limit ---------------------------------------------------------------
"$bin" bcca --monomers 256 --seed 3 -o "$w/b.agg" >/dev/null || { echo "FAIL: bcca"; exit 1; }
cp "$w/b.agg" "$w/b.before"
"$bin" export "$w/b.agg" -o "$w/b.vtp" >/dev/null && cp "$w/b.vtp" "$w/vtp.before"
full_disk() {  # name, command...: must fail with one error line, the earlier outputs untouched
  local name=$1; shift
  (ulimit -f 16; "$@") >"$w/fd.out" 2>"$w/fd.err"; local rc=$?
  if [[ $rc -ne 2 ]]; then note "full disk, $name: exit $rc, want 2 ($(tail -c 200 "$w/fd.err"))"; return; fi
  # one error line, the last (a long command's progress lines may come before it)
  [[ $(grep -c '^dustagg: error: ' "$w/fd.err") -eq 1 ]] && tail -1 "$w/fd.err" | grep -q '^dustagg: error: .*disk full' \
    || note "full disk, $name: not one clear error line: $(cat "$w/fd.err")"
  cmp -s "$w/b.agg" "$w/b.before" && cmp -s "$w/b.vtp" "$w/vtp.before" || note "full disk, $name: an earlier output changed"
  compgen -G "$w/*.tmp.*" >/dev/null && note "full disk, $name: temporary left: $(ls "$w" | grep tmp)"
  echo "ok: full disk, $name -> $(tail -1 "$w/fd.err")"
}
full_disk "bcca over an existing file" "$bin" bcca --monomers 256 --seed 4 -o "$w/b.agg"
full_disk "export over an existing file" "$bin" export "$w/b.agg" -o "$w/b.vtp"
full_disk "compress" "$bin" compress "$w/b.agg" --phi 0.2 --strain-rate 1e-3 -o "$w/c"
[[ -e $w/c_phi0.2.agg ]] && note "full disk: compress left a cell"

# --- a damaged checkpoint ---------------------------------------------------------------------------
# Long enough (about a second on an idle machine) for checkpoints to be written and the run interrupted.
compress=(compress "$w/b.agg" --phi 0.3 --strain-rate 1e-4 --log-every 20 --checkpoint-every 0.002)
"$bin" "${compress[@]}" -o "$w/full" >/dev/null 2>&1 || { echo "FAIL: compress"; exit 1; }
for case in flip truncate prev; do
  rm -f "$w/$case".*
  "$bin" "${compress[@]}" -o "$w/$case" >/dev/null 2>&1 & pid=$!
  # SIGTERM once the run has written its second checkpoint (the first is kept as .prev), however
  # long that takes.
  until [[ -e $w/$case.checkpoint.prev ]]; do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
  kill -TERM $pid 2>/dev/null; wait $pid; rc=$?
  [[ $rc -eq 130 && -f $w/$case.checkpoint ]] || { note "damaged checkpoint ($case): the run was not interrupted (exit $rc)"; continue; }
  size=$(stat -c %s "$w/$case.checkpoint")
  case $case in
    flip) printf '\xff' | dd of="$w/$case.checkpoint" bs=1 seek=$((size / 2)) conv=notrunc 2>/dev/null
          rm -f "$w/$case.checkpoint.prev"; want="starting over" ;;
    truncate) truncate -s $((size - 7)) "$w/$case.checkpoint"; rm -f "$w/$case.checkpoint.prev"; want="starting over" ;;
    prev) printf 'garbage' | dd of="$w/$case.checkpoint" bs=1 seek=100 conv=notrunc 2>/dev/null
          want="continuing from the previous checkpoint" ;;
  esac
  "$bin" "${compress[@]}" -o "$w/$case" >"$w/$case.log" 2>&1 || { note "after a damaged checkpoint ($case) compress failed: $(tail -2 "$w/$case.log")"; continue; }
  grep -q "checkpoint not used.*$want" "$w/$case.log" || note "damaged checkpoint ($case): no warning '$want': $(grep -i warn "$w/$case.log")"
  [[ -f $w/${case}_phi0.3.agg && $(data_block "$w/full_phi0.3.agg") == $(data_block "$w/${case}_phi0.3.agg") ]] \
    || note "damaged checkpoint ($case): result differs (or is missing)"
  echo "ok: damaged checkpoint ($case) -> $(grep -o 'checkpoint not used.*' "$w/$case.log" | head -1)"
done
[[ $fail -eq 0 ]] && echo "faults: study killed $kills times resumes to the same rows; full disk refused cleanly x3; damaged checkpoints x3 refused, same result"
exit $fail

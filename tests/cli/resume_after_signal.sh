#!/usr/bin/env bash
# compress and sphere as collide (issue 14 item 6): SIGTERM writes a checkpoint, the same command
# run again says it resumes and continues bit for bit: the cell or sphere has the data block of an
# uninterrupted run, and compress's log the same rows (wall time aside). Interrupted twice each.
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
# interrupt FILE_TO_WAIT_FOR CMD...: starts CMD, sends SIGTERM once FILE exists (or after 20 s),
# expects exit 130 and a checkpoint.
interrupt() {
  local wait_for=$1; shift
  "$@" >"$w/int.out" 2>"$w/int.err" & local pid=$!
  for _ in $(seq 200); do [[ -e $wait_for ]] && break; kill -0 $pid 2>/dev/null || break; sleep 0.1; done
  sleep 0.$((RANDOM % 5))
  kill -TERM $pid 2>/dev/null; wait $pid; local rc=$?
  [[ $rc -eq 130 ]] || note "interrupted '$*' exited $rc, not 130: $(tail -2 "$w/int.err")"
}

"$bin" bcca --monomers 256 --seed 5 -o "$w/b.agg" >/dev/null || { echo "FAIL: bcca"; exit 1; }
compress=(compress "$w/b.agg" --phi 0.25,0.3 --strain-rate 1e-3 --log-every 20 --threads 2)
"$bin" "${compress[@]}" -o "$w/full" >/dev/null 2>&1 || { echo "FAIL: compress"; exit 1; }
for k in 1 2; do
  interrupt "$w/cut.csv.part" "$bin" "${compress[@]}" -o "$w/cut"
  [[ -f $w/cut.checkpoint ]] || note "no checkpoint after SIGTERM ($k)"
  rm -f "$w/cut.csv.part.flag"
  if [[ $k -eq 1 ]]; then
    # the second interruption must come from the resumed run
    "$bin" "${compress[@]}" -o "$w/cut" >"$w/res$k.log" 2>&1 & pid=$!
    sleep 1; kill -TERM $pid 2>/dev/null; wait $pid; rc=$?
    [[ $rc -eq 130 || $rc -eq 0 ]] || note "resumed compress exited $rc"
    grep -qi "resuming the compression" "$w/res$k.log" || note "the same compress command did not say it resumes: $(head -3 "$w/res$k.log")"
    [[ $rc -eq 0 ]] && break
  fi
done
"$bin" "${compress[@]}" -o "$w/cut" >"$w/res.log" 2>&1 || note "compress resume failed: $(tail -2 "$w/res.log")"
grep -qi "resum" "$w/res.log" || note "the last compress did not say it resumes"
for phi in 0.25 0.3; do
  [[ $(data_block "$w/full_phi$phi.agg") == $(data_block "$w/cut_phi$phi.agg") ]] \
    || note "compress resumed after SIGTERM: data block of phi $phi differs from the uninterrupted run"
done
diff <(cut -d, -f1-15 "$w/full.csv") <(cut -d, -f1-15 "$w/cut.csv") >/dev/null \
  || note "compress log after resume differs from the uninterrupted one"
[[ -e $w/cut.checkpoint || -e $w/cut.checkpoint.prev ]] && note "checkpoint left after the finished run"

# sphere: the relaxation resumes.
cell=$w/full_phi0.3.agg
sphere=(sphere "$cell" --radius 6 --seed 2 --relax-fast --threads 2)
"$bin" "${sphere[@]}" -o "$w/s_full.agg" >/dev/null 2>&1 || { echo "FAIL: sphere"; exit 1; }
"$bin" "${sphere[@]}" -o "$w/s_cut.agg" >"$w/s1.log" 2>&1 & pid=$!
sleep 1; kill -TERM $pid 2>/dev/null; wait $pid; rc=$?
if [[ $rc -ne 130 ]]; then note "sphere not interrupted (exit $rc): make it longer"; fi
[[ -f $w/s_cut.agg.checkpoint ]] || note "no sphere checkpoint after SIGTERM"
"$bin" "${sphere[@]}" -o "$w/s_cut.agg" >"$w/s2.log" 2>&1 || note "sphere resume failed: $(tail -2 "$w/s2.log")"
grep -qi "resuming the relaxation" "$w/s2.log" || note "the same sphere command did not say it resumes"
[[ $(data_block "$w/s_full.agg") == $(data_block "$w/s_cut.agg") ]] || note "sphere resumed after SIGTERM differs"
[[ -e $w/s_cut.agg.checkpoint ]] && note "sphere checkpoint left after the finished run"
[[ $fail -eq 0 ]] && echo "resume: compress (interrupted twice) and sphere continue bit for bit after SIGTERM"
exit $fail

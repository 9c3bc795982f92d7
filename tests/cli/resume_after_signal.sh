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
# interrupt CONDITION CMD...: starts CMD (output in $w/int.log), sends SIGTERM as soon as the shell
# condition holds (an event of the run, polled however long it takes: no clock decides where the
# signal lands), expects exit 130.
interrupt() {
  local cond=$1; shift
  "$@" >"$w/int.log" 2>&1 & local pid=$!
  until eval "$cond"; do kill -0 $pid 2>/dev/null || break; sleep 0.05; done
  eval "$cond" || note "'$*' ended before '$cond' held: $(tail -2 "$w/int.log")"
  kill -TERM $pid 2>/dev/null; wait $pid; local rc=$?
  [[ $rc -eq 130 ]] || note "interrupted '$*' exited $rc, not 130: $(tail -2 "$w/int.log")"
}

"$bin" bcca --monomers 256 --seed 5 -o "$w/b.agg" >/dev/null || { echo "FAIL: bcca"; exit 1; }
compress=(compress "$w/b.agg" --phi 0.25,0.3 --strain-rate 2e-4 --log-every 20 --threads 2)
"$bin" "${compress[@]}" -o "$w/full" >/dev/null 2>&1 || { echo "FAIL: compress"; exit 1; }
interrupt '[[ -s $w/cut.csv.part ]]' "$bin" "${compress[@]}" -o "$w/cut"
[[ -f $w/cut.checkpoint ]] || note "no checkpoint after SIGTERM"
# The resumed run is interrupted too (once it has said that it resumes), then resumed to the end.
interrupt 'grep -q "resuming the compression" "$w/int.log"' "$bin" "${compress[@]}" -o "$w/cut"
grep -q "resuming the compression" "$w/int.log" || note "the same compress command did not say it resumes: $(head -2 "$w/int.log")"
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
sphere=(sphere "$cell" --radius 9 --seed 2 --relax-fast --relax-min 8000 --threads 2)
"$bin" "${sphere[@]}" -o "$w/s_full.agg" >/dev/null 2>&1 || { echo "FAIL: sphere"; exit 1; }
interrupt 'grep -q "sphere:" "$w/int.log"' "$bin" "${sphere[@]}" -o "$w/s_cut.agg"
[[ -f $w/s_cut.agg.checkpoint ]] || note "no sphere checkpoint after SIGTERM"
"$bin" "${sphere[@]}" -o "$w/s_cut.agg" >"$w/s2.log" 2>&1 || note "sphere resume failed: $(tail -2 "$w/s2.log")"
grep -qi "resuming the relaxation" "$w/s2.log" || note "the same sphere command did not say it resumes"
[[ $(data_block "$w/s_full.agg") == $(data_block "$w/s_cut.agg") ]] || note "sphere resumed after SIGTERM differs"
[[ -e $w/s_cut.agg.checkpoint ]] && note "sphere checkpoint left after the finished run"
[[ $fail -eq 0 ]] && echo "resume: compress (interrupted twice) and sphere continue bit for bit after SIGTERM"
exit $fail

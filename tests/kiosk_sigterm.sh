#!/usr/bin/env bash
# SIGTERM (systemctl stop) ends the kiosk cleanly within a second: exit status 0, the stop and
# the end in its log. The real program, offscreen, on ALSA's null device.
#   tests/kiosk_sigterm.sh PATH/TO/rosto SCRIPT
set -euo pipefail
rosto=$1
script=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'pcm.!default { type null }\nctl.!default { type hw card 0 }\n' >"$work/null.conf"
SDL_VIDEODRIVER=dummy ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:$work/null.conf HOME=$work \
    "$rosto" kiosk --script "$script" --demo --windowed 640x480 --run-for 120 2>"$work/log" &
pid=$!
for _ in $(seq 300); do
    grep -q "rosto: kiosk: started" "$work/log" && break
    sleep 0.1
done
grep -q "rosto: kiosk: started" "$work/log" || { cat "$work/log"; echo "the kiosk did not start"; exit 1; }
sleep 2  # mid-session, speaking
start=$(date +%s%N)
kill -TERM "$pid"
status=0
wait "$pid" || status=$?
ms=$((($(date +%s%N) - start) / 1000000))
cat "$work/log"
echo "exit status $status, $ms ms after SIGTERM"
((status == 0)) || { echo "FAIL: exit status $status"; exit 1; }
((ms < 1000)) || { echo "FAIL: $ms ms to stop (more than a second)"; exit 1; }
grep -q "rosto: kiosk: stop requested" "$work/log" || { echo "FAIL: no stop record"; exit 1; }
grep -q "rosto: kiosk: stopped after" "$work/log" || { echo "FAIL: no end record"; exit 1; }

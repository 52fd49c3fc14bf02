#!/usr/bin/env bash
# The fleet figures as a fleet reads them: the kiosk, under the unit's umask, writes its
# metrics_file; Debian's node_exporter, as another user, serves them on /metrics through its
# textfile collector.
#   tests/fleet_figures_collector.sh PATH/TO/rosto SCRIPT
set -euo pipefail
rosto=$(realpath "$1")
script=$(realpath "$2")
exporter=$(command -v prometheus-node-exporter || true)
if [[ -z $exporter || $(id -u) -ne 0 ]]; then
    echo "SKIPPED: needs prometheus-node-exporter (tools/debian-packages.txt) and root to run it as nobody"
    exit 77
fi
work=$(mktemp -d)
exporter_pid=
trap '[[ -n $exporter_pid ]] && kill "$exporter_pid" 2>/dev/null; rm -rf "$work"' EXIT
chmod 755 "$work"
mkdir -m 755 "$work/textfile"
printf 'script %s\nmetrics_file %s/textfile/rosto.prom\n' "$script" "$work" >"$work/kiosk.conf"
printf 'pcm.!default { type null }\nctl.!default { type hw card 0 }\n' >"$work/null.conf"
(umask 0077 && SDL_VIDEODRIVER=dummy ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:$work/null.conf \
    HOME=$work "$rosto" kiosk --config "$work/kiosk.conf" --demo --windowed 640x480 --run-for 6 \
    2>"$work/kiosk.log") || { cat "$work/kiosk.log"; echo "FAIL: the kiosk did not run"; exit 1; }
ls -l "$work/textfile"
for port in $(shuf -i 20000-60000 -n 5); do
    runuser -u nobody -- "$exporter" --collector.disable-defaults --collector.textfile \
        --collector.textfile.directory="$work/textfile" \
        --web.listen-address="127.0.0.1:$port" 2>"$work/exporter.log" &
    exporter_pid=$!
    for _ in $(seq 50); do
        if curl -sf "http://127.0.0.1:$port/metrics" >"$work/metrics" 2>/dev/null; then
            break 2
        fi
        kill -0 "$exporter_pid" 2>/dev/null || break
        sleep 0.1
    done
    kill "$exporter_pid" 2>/dev/null || true
    exporter_pid=
done
[[ -s $work/metrics ]] || { cat "$work/exporter.log"; echo "FAIL: node_exporter did not serve"; exit 1; }
grep '^rosto_\|^node_textfile_scrape_error' "$work/metrics"
grep -q '^node_textfile_scrape_error 0' "$work/metrics" ||
    { echo "FAIL: node_exporter could not read the kiosk's file"; exit 1; }
grep -q '^rosto_utterances_total [1-9]' "$work/metrics" ||
    { echo "FAIL: the kiosk's figures are not on /metrics"; exit 1; }
echo "node_exporter as nobody serves the kiosk's figures"

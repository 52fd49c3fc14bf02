#!/usr/bin/env bash
# Soak (not part of CI): does the resident memory stay flat over a long run?
#  1. `rosto soak`: UTTERANCES (default 10000) varied sentences through the whole per-utterance
#     path in one process (normalise, eSpeak NG, viseme track, the mouth drawn on the audio clock
#     as the kiosk draws it, audio played through PortAudio to ALSA's null device, every seventh
#     interrupted);
#  2. the kiosk in demo mode offscreen (SDL dummy driver) for KIOSK_SECONDS (default 3600), its
#     VmRSS sampled every 30 s.
# Each prints its RSS at the start, after warm-up and at the end; the script fails (exit 1) when
# either grew more than 1024 kB after warm-up. Needs the build in build/.
#   tools/soak.sh [UTTERANCES] [KIOSK_SECONDS]     (0 skips that part: tools/soak.sh 0 3600)
set -euo pipefail
cd "$(dirname "$0")/.."
utterances=${1:-10000}
kioskSeconds=${2:-3600}
limitKb=1024
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'pcm.!default { type null }\nctl.!default { type hw card 0 }\n' >"$work/null.conf"
# The null device discards samples without pacing; HOME is the scratch folder so that a user's
# ~/.asoundrc does not choose another device.
export ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:$work/null.conf HOME=$work
failed=0

if ((utterances > 0)); then
    build/bin/rosto soak --utterances "$utterances" --warm-up $((utterances / 10)) \
        --every $(((utterances + 19) / 20)) 2>"$work/soak.log" | tee "$work/soak.out"
    growth=$(sed -n 's/.*growth_after_warm_up_kb=\(-\?[0-9]*\).*/\1/p' "$work/soak.out")
    if [[ -z $growth ]] || ((growth > limitKb)); then
        echo "soak: FAILED: the per-utterance path grew ${growth:-?} kB after warm-up" \
            "(limit $limitKb)"
        tail -5 "$work/soak.log"
        failed=1
    fi
fi

if ((kioskSeconds > 0)); then
    rss() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status" 2>/dev/null; }
    SDL_VIDEODRIVER=dummy build/bin/rosto kiosk --script config/scripts/banco.yaml --demo \
        --windowed 1280x720 --run-for "$kioskSeconds" 2>"$work/kiosk.log" &
    pid=$!
    sleep 5
    start=$(rss "$pid")
    warm=$start
    last=$start
    warmAt=$((kioskSeconds / 10))
    elapsed=5
    while kill -0 "$pid" 2>/dev/null; do
        sleep 30
        elapsed=$((elapsed + 30))
        now=$(rss "$pid" || true)
        [[ -n $now ]] || break
        last=$now
        if ((elapsed - 30 < warmAt && elapsed >= warmAt)); then
            warm=$now
        fi
        if ((elapsed % 600 < 30 || elapsed < 60)); then
            echo "kiosk soak: ${elapsed} s, rss ${now} kB"
        fi
    done
    status=0
    wait "$pid" || status=$?
    echo "kiosk soak: seconds=$kioskSeconds exit=$status rss_start_kb=$start" \
        "rss_after_warm_up_kb=$warm rss_end_kb=$last growth_after_warm_up_kb=$((last - warm))"
    if ((status != 0 || last - warm > limitKb)); then
        echo "kiosk soak: FAILED (exit $status, growth $((last - warm)) kB, limit $limitKb)"
        tail -5 "$work/kiosk.log"
        failed=1
    fi
fi
exit "$failed"

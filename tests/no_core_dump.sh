#!/usr/bin/env bash
# A crash leaves no copy of what a customer typed: `rosto dialogue` and the kiosk, each killed
# with SIGABRT after the customer typed 123456, with the core limit raised, write no core file
# (the process makes itself undumpable at start). A control process killed the same way first
# shows that this machine would write one; where it would not (cores piped to a handler, a hard
# limit of 0), the test is skipped (exit 77) saying why.
#   tests/no_core_dump.sh PATH/TO/rosto CONFIG_DIR
set -euo pipefail
rosto=$(realpath "$1")
config=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! ulimit -c unlimited 2>/dev/null; then
    echo "SKIP: the core limit cannot be raised here"
    exit 77
fi
pattern=$(cat /proc/sys/kernel/core_pattern)
if [[ $pattern == \|* || $pattern == /* ]]; then
    echo "SKIP: cores go to '$pattern', not to the working folder"
    exit 77
fi
cores() { find "$work" -maxdepth 1 -name 'core*' -type f; }
bash -c 'kill -ABRT $$' 2>/dev/null || true
if [[ -z $(cores) ]]; then
    echo "SKIP: a process killed with SIGABRT leaves no core here (core_pattern '$pattern')"
    exit 77
fi
echo "control: a shell killed with SIGABRT left $(cores | xargs -n1 basename)"
rm -f core*

fail=0
check() {  # what, pid
    local status=0
    kill -ABRT "$2"
    wait "$2" || status=$?
    echo "$1: exit status $status after SIGABRT"
    if [[ -n $(cores) ]]; then
        echo "FAIL: $1 wrote a core: $(cores | xargs -n1 basename)," \
            "$(cat $(cores) | grep -c 123456 || true) copies of the typed digits"
        fail=1
        rm -f core*
    else
        echo "$1: no core file"
    fi
}

(printf '1\n123456\n'; sleep 30) | "$rosto" dialogue --script "$config/scripts/banco.yaml" \
    --hour 10 >"$work/dialogue.out" 2>&1 &
dialogue=$!  # the pipeline's last command: rosto itself
sleep 2
check "rosto dialogue" "$dialogue"

printf 'pcm.!default { type null }\nctl.!default { type hw card 0 }\n' >"$work/null.conf"
SDL_VIDEODRIVER=dummy ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:$work/null.conf HOME=$work \
    "$rosto" kiosk --script "$config/scripts/banco.yaml" --demo --windowed 320x240 \
    --run-for 120 --hour 10 2>"$work/kiosk.log" &
kiosk=$!
# the demo customer types the account number 123456 within its first minute
for _ in $(seq 600); do
    grep -q "node conta_" "$work/kiosk.log" 2>/dev/null && break
    sleep 0.1
done
sleep 3
check "rosto kiosk" "$kiosk"
exit "$fail"

#!/usr/bin/env bash
# Checks a built rosto .deb as a terminal would get it: its file list and conffiles, lintian
# (no error), the unit file (systemd-analyze verify), the manual, and the program unpacked into a
# folder of its own (dpkg-deb -x) run against its installed data only: visemes, check-script on
# every installed script, and a short offscreen kiosk run from its /etc/rosto/kiosk.conf.
#   tools/check-package.sh PATH/TO/rosto_VERSION_ARCH.deb
set -euo pipefail
deb=$(realpath "${1:?usage: $0 PACKAGE.deb}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() {
    echo "check-package: $*" >&2
    exit 1
}

dpkg-deb -c "$deb" | awk '{ print $6 }' | sed 's|^\./||' >"$work/files"
for expected in usr/bin/rosto usr/share/rosto/config/phonetics/pt-br.visemes \
    usr/share/rosto/config/speech/pt-br.normalizer usr/share/rosto/presenter/manifest.txt \
    usr/share/man/man1/rosto.1.gz usr/share/doc/rosto/copyright usr/share/doc/rosto/changelog.gz \
    etc/rosto/kiosk.conf etc/rosto/settings.conf etc/rosto/wording.conf etc/rosto/scripts/banco.yaml \
    lib/systemd/system/rosto-kiosk.service usr/lib/sysusers.d/rosto.conf; do
    grep -qx "$expected" "$work/files" || fail "not in the package: $expected"
done
if grep -q "/build/\|^home/\|^work/" "$work/files"; then
    fail "a build path in the package: $(grep "/build/\|^home/\|^work/" "$work/files" | head -1)"
fi
dpkg-deb --ctrl-tarfile "$deb" | tar -x -C "$work" ./conffiles
for conffile in /etc/rosto/kiosk.conf /etc/rosto/settings.conf /etc/rosto/wording.conf \
    /etc/rosto/scripts/banco.yaml; do
    grep -qx "$conffile" "$work/conffiles" || fail "not a conffile: $conffile"
done
echo "check-package: $(wc -l <"$work/files") entries, $(wc -l <"$work/conffiles") conffiles"

if command -v lintian >/dev/null; then
    lintian "$deb" >"$work/lintian" 2>&1 || true
    grep -v "running with root privileges" "$work/lintian" | sed 's/^/  lintian: /' || true
    if grep -q "^E: " "$work/lintian"; then
        fail "lintian reports errors"
    fi
    echo "check-package: lintian: $(grep -c "^E: " "$work/lintian" || true) errors," \
        "$(grep -c "^W: " "$work/lintian" || true) warnings"
else
    echo "check-package: lintian is not installed: not checked"
fi

root=$work/root
mkdir "$root"
dpkg-deb -x "$deb" "$root"
rosto() {
    env -u ROSTO_CONFIG_DIR -u ROSTO_PRESENTER_DIR "$root/usr/bin/rosto" "$@"
}
out=$(rosto visemes --phones "$root/usr/share/rosto/config/samples/ola-bom-dia.phones")
[[ $out == start_ms$'\t'duration_ms* ]] || fail "installed visemes: $out"
for script in "$root"/etc/rosto/scripts/*.yaml; do
    rosto check-script "$script" >/dev/null || fail "installed check-script $script"
done
echo "check-package: installed rosto read its tables and the $(ls "$root"/etc/rosto/scripts/*.yaml | wc -l) installed scripts"
man --warnings -l "$root/usr/share/man/man1/rosto.1.gz" >/dev/null 2>"$work/man" || true
[[ ! -s $work/man ]] || fail "the manual: $(head -3 "$work/man")"
printf 'pcm.!default { type null }\nctl.!default { type hw card 0 }\n' >"$work/null.conf"
status=0
SDL_VIDEODRIVER=dummy ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:$work/null.conf HOME=$work \
    rosto kiosk --demo --run-for 3 --windowed 800x600 --screenshot "$work/kiosk.png" \
    >/dev/null 2>"$work/kiosk.log" || status=$?
((status == 0)) || fail "installed kiosk (exit $status): $(tail -3 "$work/kiosk.log")"
grep -q "rosto: kiosk: started: script $root/etc/rosto/scripts/banco.yaml" "$work/kiosk.log" ||
    fail "the installed kiosk did not run /etc/rosto's script: $(head -3 "$work/kiosk.log")"
[[ -s $work/kiosk.png ]] || fail "the installed kiosk showed nothing"
echo "check-package: installed kiosk ran 3 s offscreen from its /etc/rosto/kiosk.conf"

if command -v systemd-analyze >/dev/null; then
    # the unit as shipped, its program where the package was unpacked
    mkdir "$work/units"
    sed "s|/usr/bin/rosto|$root/usr/bin/rosto|" "$root/lib/systemd/system/rosto-kiosk.service" \
        >"$work/units/rosto-kiosk.service"
    systemd-analyze verify --man=no "$work/units/rosto-kiosk.service" >"$work/verify" 2>&1 ||
        fail "systemd-analyze verify: $(cat "$work/verify")"
    [[ ! -s $work/verify ]] || fail "systemd-analyze verify: $(cat "$work/verify")"
    echo "check-package: systemd-analyze verify rosto-kiosk.service: clean"
    # the unit's exposure (0 safe ... 10 exposed): at most 4.0, "OK"
    (cd "$work/units" && systemd-analyze security --offline=true --no-pager rosto-kiosk.service) \
        >"$work/security" 2>&1 || true
    score=$(sed -n 's/.*Overall exposure level for rosto-kiosk.service: \([0-9.]*\).*/\1/p' \
        "$work/security")
    [[ -n $score ]] || fail "systemd-analyze security gave no score: $(tail -3 "$work/security")"
    awk -v s="$score" 'BEGIN { exit !(s <= 4.0) }' ||
        fail "systemd-analyze security: exposure $score, more than 4.0"
    echo "check-package: systemd-analyze security rosto-kiosk.service: exposure $score"
    # what keeps a customer's input in the process and the console the attendant's
    for setting in LimitCORE=0 UMask=0077 StandardInput=tty TTYReset=yes TTYVHangup=yes \
        TTYVTDisallocate=yes DevicePolicy=closed SystemCallFilter=@system-service \
        ProtectKernelLogs=yes ProtectClock=yes RestrictNamespaces=yes IPAddressDeny=any \
        ReadWritePaths=-/var/lib/prometheus/node-exporter; do
        grep -qx "$setting" "$work/units/rosto-kiosk.service" ||
            fail "the unit does not set $setting"
    done
else
    echo "check-package: systemd-analyze is not installed: the unit is not checked"
fi

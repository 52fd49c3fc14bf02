#!/usr/bin/env bash
# rosto(1), generated from the program's own help (the CLI11 definitions that parse the
# arguments), so the manual cannot drift from the program. Writes roff to standard output.
#   tools/man-page.sh PATH/TO/rosto > rosto.1
set -euo pipefail
rosto=${1:?usage: $0 PATH/TO/rosto}
version=$("$rosto" version | awk '{ print $2 }')

# Help text as literal roff: backslashes doubled, a leading '.' or "'" protected.
literal() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }

commands=$("$rosto" --help | awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }')

cat <<ROFF
.TH ROSTO 1 "" "rosto $version" "User Commands"
.SH NAME
rosto \\- a photographic, talking attendant for self-service kiosks (Brazilian Portuguese)
.SH SYNOPSIS
.B rosto
.I COMMAND
.RI [ OPTIONS ]
.SH DESCRIPTION
Rosto puts a talking face on the screen of a self-service kiosk: it speaks Brazilian Portuguese
with eSpeak NG, its lips in sync with the voice, and guides the customer through a dialogue
script by touch or keypad. Everything runs offline.
.PP
.B rosto kiosk
runs the attendant full screen; without
.B \\-\\-script
it reads the operator's
.IR /etc/rosto/kiosk.conf .
The service
.B rosto-kiosk.service
runs it at boot.
.SH OPTIONS
.nf
ROFF
"$rosto" --help | literal
echo ".fi"
echo ".SH COMMANDS"
for command in $commands; do
    case $command in help | version) continue ;; esac
    echo ".SS rosto $command"
    echo ".nf"
    "$rosto" "$command" --help | literal
    echo ".fi"
done
cat <<ROFF
.SH FILES
.TP
.I /etc/rosto/kiosk.conf
the operator's choice of script, presenter and volume
.TP
.I /etc/rosto/settings.conf
the voice: rate, pitch, volume, variant
.TP
.I /etc/rosto/scripts/
the dialogue scripts shipped, to be edited by the operator
.TP
.I /usr/share/rosto/
the phonetic tables, the normaliser's words, the built-in presenter
.SH ENVIRONMENT
.TP
.B ROSTO_CONFIG_DIR
a data folder to use instead of the installed one (its settings.conf and kiosk.conf too)
.TP
.B ROSTO_PRESENTER_DIR
the built-in presenter's image base
.TP
.B SDL_VIDEODRIVER
kmsdrm on a terminal without a desktop, offscreen or dummy where there is no display
.SH EXIT STATUS
0 success, 2 bad arguments or input (the message names file:line), 1 other failure.
ROFF

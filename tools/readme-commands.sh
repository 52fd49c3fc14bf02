#!/usr/bin/env bash
# The README's command reference is the program's own help text (the same CLI11 definitions
# that parse the arguments), so the two cannot drift.
#   tools/readme-commands.sh ROSTO            print the reference
#   tools/readme-commands.sh ROSTO --update   rewrite it in README.md
#   tools/readme-commands.sh ROSTO --check    fail when README.md differs (a test runs this)
set -euo pipefail
rosto=${1:?usage: $0 PATH/TO/rosto [--update|--check]}
mode=${2:-}
cd "$(dirname "$0")/.."

reference() {
    echo '```'
    "$rosto" --help
    for command in $("$rosto" --help | awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1 }'); do
        case $command in help | version) continue ;; esac
        echo
        "$rosto" "$command" --help
    done
    echo '```'
}

begin='<!-- commands:begin (tools/readme-commands.sh writes this part) -->'
end='<!-- commands:end -->'
generated=$(reference)
case $mode in
    '') printf '%s\n' "$generated" ;;
    --update | --check)
        current=$(awk -v b="$begin" -v e="$end" '$0 == e { on = 0 } on { print } $0 == b { on = 1 }' README.md)
        if [[ $mode == --check ]]; then
            if [[ $current != "$generated" ]]; then
                diff <(printf '%s\n' "$current") <(printf '%s\n' "$generated") || true
                echo "README.md: the command reference differs from the program's help; run" \
                    "tools/readme-commands.sh build/bin/rosto --update" >&2
                exit 1
            fi
            echo "README.md: the command reference matches the program's help"
            exit 0
        fi
        awk -v b="$begin" -v e="$end" -v file=<(printf '%s\n' "$generated") '
            $0 == b { print; while ((getline line < file) > 0) print line; skip = 1; next }
            $0 == e { skip = 0 }
            !skip { print }' README.md > README.md.partial
        mv README.md.partial README.md
        ;;
    *) echo "usage: $0 PATH/TO/rosto [--update|--check]" >&2; exit 2 ;;
esac

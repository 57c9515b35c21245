#!/usr/bin/env bash
# Regenerate every reference table of the conformance corpus from the .fll
# engines and their .inputs.fld tables, with both oracles:
#   NN_topic.fuzzylite6.fld   fuzzylite 6.0 command line (Debian package `fuzzylite`)
#   NN_topic.pyfuzzylite.fld  pyfuzzylite 8 (`pip install pyfuzzylite`)
# A per-tool variant NN_topic.fuzzylite6.fll or NN_topic.pyfuzzylite.fll, when
# present, is used instead of NN_topic.fll for that tool.
# CI never runs this; tests read the committed references. Fails loudly when a
# tool is missing, has an unexpected version, or cannot evaluate an engine.
set -euo pipefail
cd "$(dirname "$0")"
export LC_ALL=C

die() { echo "regenerate.sh: $*" >&2; exit 1; }

command -v fuzzylite >/dev/null || die "fuzzylite 6 CLI not found (apt-get install fuzzylite)"
command -v python3 >/dev/null || die "python3 not found"
fl6_version=$(fuzzylite --help 2>&1 | sed -n 's/^version: //p')
[ "$fl6_version" = "6.0" ] || die "expected fuzzylite version 6.0, found '${fl6_version}'"
py_version=$(python3 -c 'import fuzzylite; print(fuzzylite.__version__)' 2>/dev/null) \
    || die "pyfuzzylite not importable (pip install pyfuzzylite)"
case "$py_version" in 8.*) ;; *) die "expected pyfuzzylite 8.x, found '${py_version}'" ;; esac
echo "fuzzylite ${fl6_version}, pyfuzzylite ${py_version}"

status=0
tmp_err=$(mktemp)
trap 'rm -f "$tmp_err"' EXIT
for inputs in [0-9][0-9]_*.inputs.fld; do
    base=${inputs%.inputs.fld}
    fl6_engine=$base.fll; [ -f "$base.fuzzylite6.fll" ] && fl6_engine=$base.fuzzylite6.fll
    py_engine=$base.fll; [ -f "$base.pyfuzzylite.fll" ] && py_engine=$base.pyfuzzylite.fll
    [ -f "$base.fuzzylite6.none" ] && fl6_engine=
    [ -f "$base.pyfuzzylite.none" ] && py_engine=

    if [ -n "$fl6_engine" ]; then
        # -decimals 15: fixed notation with 15 decimals; the first line of the
        # inputs (the names) is skipped by fuzzylite's header detection.
        # fuzzylite 6 reports some errors on stderr yet exits 0: treat any
        # stderr output as a failure.
        if ! fuzzylite -i "$fl6_engine" -of fld -d "$inputs" -decimals 15 \
                -dheader true -dinputs true -o "$base.fuzzylite6.fld.tmp" 2>"$tmp_err" \
                || [ -s "$tmp_err" ]; then
            cat "$tmp_err" >&2
            echo "FAILED fuzzylite 6: $base" >&2; status=1; rm -f "$base.fuzzylite6.fld.tmp"
        else
            mv "$base.fuzzylite6.fld.tmp" "$base.fuzzylite6.fld"
        fi
    fi
    if [ -n "$py_engine" ]; then
        if ! python3 pyfuzzylite_fld.py "$py_engine" "$inputs" "$base.pyfuzzylite.fld.tmp"; then
            echo "FAILED pyfuzzylite: $base" >&2; status=1; rm -f "$base.pyfuzzylite.fld.tmp"
        else
            mv "$base.pyfuzzylite.fld.tmp" "$base.pyfuzzylite.fld"
        fi
    fi
    for ref in "$base.fuzzylite6.fld" "$base.pyfuzzylite.fld"; do
        [ -f "$ref" ] || continue
        want=$(( $(grep -cv '^\s*$' "$inputs") ))
        got=$(grep -cv '^\s*$' "$ref")
        [ "$want" = "$got" ] || { echo "ROW COUNT $ref: $got lines, inputs have $want" >&2; status=1; }
    done
done
python3 compare.py > differences.txt || status=1
[ $status = 0 ] || die "some references could not be produced (see above)"
echo "done; differences between the tools are in differences.txt"

#!/bin/sh
# Regenerates *.octave.txt from *.fis with the Octave fuzzy-logic-toolkit (Debian package
# octave-fuzzy-logic-toolkit 0.4.6): one row per input row, the inputs then the outputs,
# 17 significant digits. Run from this folder: ./octave_reference.sh
set -e
for fis in *.fis; do
  base=${fis%.fis}
  [ -f "$base.inputs.txt" ] || continue
  octave --no-gui --quiet --eval "pkg load fuzzy-logic-toolkit; fis = readfis('$fis'); x = load('$base.inputs.txt'); y = evalfis(x, fis, 101); fid = fopen('$base.octave.txt', 'w'); fprintf(fid, [repmat('%.17g ', 1, columns(x) + columns(y) - 1) '%.17g\n'], [x y]'); fclose(fid);"
done

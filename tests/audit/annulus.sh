#!/bin/sh
# Fake reconstructor: ignores its input points ($1) and writes a fixed annulus to $2 (OFF).
# Construction: inner square 0-3 (z=0, radius 1), outer square 4-7 (radius 2); for each
# i in 0..3 the quad (i, i+1, 4+i+1, 4+i) split into two triangles.
# V = 8, E = 4 inner + 4 outer + 4 radial + 4 diagonal = 16, F = 8: χ = 0, two boundary
# loops (the two squares), orientable, one component.
# Optional $3: a file to which one line is appended per run (tests count runs with it).
if [ -n "$3" ]; then echo run >> "$3"; fi
cat > "$2" <<'MESH'
OFF
8 8 0
1 0 0
0 1 0
-1 0 0
0 -1 0
2 0 0
0 2 0
-2 0 0
0 -2 0
3 0 1 5
3 0 5 4
3 1 2 6
3 1 6 5
3 2 3 7
3 2 7 6
3 3 0 4
3 3 4 7
MESH

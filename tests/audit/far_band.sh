#!/bin/sh
# Fake reconstructor: ignores its input points ($1) and writes the catalogue's band:twists=3
# triangulation (made by the isopeel executable $3) moved by 10 along x to $2: the right
# surface up to isotopy — same topology and boundary knot — but 10 away from Σ (whose
# radius is 1 and width 0.3), far beyond any sample's α.
"$3" sample band:twists=3 --mesh --resolution 64 -o "$2.tmp.off" >/dev/null || exit 1
# OFF: line 1 "OFF", line 2 the counts, then V vertex lines whose first number is x.
awk 'NR == 1 { print; next }
     NR == 2 { print; vertices = $1; next }
     vertices > 0 { $1 = $1 + 10; print; vertices--; next }
     { print }' "$2.tmp.off" > "$2" && rm -f "$2.tmp.off"

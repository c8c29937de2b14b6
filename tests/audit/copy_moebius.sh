#!/bin/sh
# Fake reconstructor: ignores its input points ($1) and writes the catalogue's Möbius band
# triangulation to $2, made by the isopeel executable given as $3. Its homeomorphism type is
# that of every odd band (χ = 0, one boundary loop, non-orientable); its boundary is an
# unknot (knot determinant 1), not the trefoil (3) of band:twists=3.
exec "$3" sample moebius --mesh --resolution 64 -o "$2" >/dev/null

# isopeel::reference — the paper's PEEL on CGAL's Delaunay triangulation (EPICK), peel
# sequences and their checks.

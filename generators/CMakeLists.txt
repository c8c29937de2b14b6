# isopeel::generators — known surfaces with boundary, samplers, sample quality, RapidCheck
# recipes. Dependency rule: no CGAL (Eigen and isopeel::verify's complex type only).

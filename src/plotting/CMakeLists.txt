# SVG figures (docs/plots.md): the canvas/figure class and the figure builders of shipfit plot and
# shipfit report. Written here rather than with a plotting library: Debian 12 has no maintained C++
# library that writes self-contained, inline-embeddable SVG with equal-aspect axes and dimension lines.
shipfit_add_library(plotting SOURCES figure.cc plots.cc DEPS shipfit::trials shipfit::characteristics)

# Filling incomplete derivative sets from the particulars (docs/filling.md): Clarke et al. (1983)
# hull regressions, rudder lift-slope estimate, mass and inertia.
shipfit_add_library(estimation SOURCES clarke1983.cc rudder_lift.cc fill.cc DEPS shipfit::coefficients)

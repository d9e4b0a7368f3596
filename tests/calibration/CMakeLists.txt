# tests for src/calibration: the curve format, the misfit and the recovery of known parameters from a
# curve the DEM made (a small pillar, a few seconds).
chanfrac_add_test(test_calibration SOURCES test_pillar_curve.cpp test_calibrate_proppant.cpp
                  LIBS calibration dem_engine LABELS dem)

davit_add_test(NAME test_motion SOURCES test_motion.cpp LIBS davit_motion LABELS unit)
# With the project's own panel method (a few seconds per case).
davit_add_test(NAME test_motion_bem SOURCES test_motion_bem.cpp
               LIBS davit_motion davit_hydro davit_mesh LABELS unit)
# The demo vessels' natural roll periods with the panel method (about a minute: slow).
davit_add_test(NAME test_demo_vessels SOURCES test_demo_vessels.cpp
               LIBS davit_motion davit_hydro davit_mesh LABELS slow TIMEOUT 300)
# Forward speed with encounter-frequency scattering (issue 16), panel method on small hulls.
davit_add_test(NAME test_forward_speed SOURCES test_forward_speed.cpp
               LIBS davit_motion davit_hydro davit_mesh davit_store LABELS unit TIMEOUT 300)
# Stability, the vessel lid key, lids from the input against Davit's lid (issue 15).
davit_add_test(NAME test_vessel_inputs SOURCES test_vessel_inputs.cpp
               LIBS davit_motion davit_hydro davit_mesh LABELS unit TIMEOUT 300)
# The pair's speed-term identities, the scattering plan's guard, static divergence (issue 16).
davit_add_test(NAME test_speed_checks SOURCES test_speed_checks.cpp
               LIBS davit_motion davit_hydro davit_mesh LABELS unit TIMEOUT 300)

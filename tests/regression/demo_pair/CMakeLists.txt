# The frigate + RHIB demo pair at the bundled 1.5 m gap (issue 5): every frequency solved, lids
# on both, reciprocity, B semi-definite and Haskind per body. See test_demo_pair.cpp.
davit_add_test(NAME test_demo_pair SOURCES test_demo_pair.cpp LIBS davit_study davit_motion davit_mesh
               LABELS regression slow TIMEOUT 600)

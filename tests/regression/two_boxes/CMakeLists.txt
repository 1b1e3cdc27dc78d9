# Two bodies with interaction: Aquaplus two-box case (kh > pi window), identities, far-apart
# pair, mirrored pair. See the header of test_two_boxes.cpp and README.md.
davit_add_test(NAME test_two_boxes SOURCES test_two_boxes.cpp LIBS davit_hydro
               LABELS regression slow TIMEOUT 600)

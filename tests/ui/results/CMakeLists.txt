# The results tab on a finished run (offscreen): polar plots of every parameter, RMS vs
# significant, hover/select read-out, cell charts, export, limits editor, operability map,
# what-if recompute, cache view. A coarse copy of the demo pair keeps the run short.
davit_add_test(NAME test_results_tab SOURCES test_results_tab.cpp LIBS davit_ui LABELS gui
               TIMEOUT 240)

davit_add_test(NAME test_study_document SOURCES test_study_document.cpp LIBS davit_study LABELS unit)
davit_add_test(NAME test_results_io SOURCES test_results_io.cpp LIBS davit_study LABELS unit)
# Results cache of the pipeline (issue 9): a small box pair, a few seconds.
davit_add_test(NAME test_pipeline_cache SOURCES test_pipeline_cache.cpp LIBS davit_study
               LABELS unit TIMEOUT 120)
# Time-domain simulation of a study cell (issue 21 phase 2): linear limit against the frequency
# domain (interaction, alone, free-floating: 8 seeds x 133 min each; 167 min at speed), the
# surface below the tip across the configurations, seeds, refused requests (a few minutes).
davit_add_test(NAME test_study_simulation SOURCES test_study_simulation.cpp LIBS davit_study
               LABELS unit TIMEOUT 900)
davit_add_test(NAME test_crane SOURCES test_crane.cpp LIBS davit_study LABELS unit)
# Launch-and-recovery layer of the pipeline (issue 17): parameter 2, port/starboard mirror,
# truncated grids, free-floating boat; the box pair of test_pipeline_cache, four runs.
davit_add_test(NAME test_pipeline_lar SOURCES test_pipeline_lar.cpp LIBS davit_study
               LABELS unit TIMEOUT 300)
# What an edit invalidates (issue 18): study and vessel fields against study/invalidation.h.
davit_add_test(NAME test_invalidation SOURCES test_invalidation.cpp LIBS davit_study LABELS unit)

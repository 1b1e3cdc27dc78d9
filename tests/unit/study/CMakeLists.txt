davit_add_test(NAME test_study_document SOURCES test_study_document.cpp LIBS davit_study LABELS unit)
davit_add_test(NAME test_results_io SOURCES test_results_io.cpp LIBS davit_study LABELS unit)
# Results cache of the pipeline (issue 9): a small box pair, a few seconds.
davit_add_test(NAME test_pipeline_cache SOURCES test_pipeline_cache.cpp LIBS davit_study
               LABELS unit TIMEOUT 120)
# Time-domain simulation of a study cell (issue 21 phase 2): linear limit against the frequency
# domain (pair and alone, 8 seeds x 133 min each, 167 min at speed), seeds, refused requests (a few minutes).
davit_add_test(NAME test_study_simulation SOURCES test_study_simulation.cpp LIBS davit_study
               LABELS unit TIMEOUT 900)

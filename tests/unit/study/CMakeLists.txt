davit_add_test(NAME test_study_document SOURCES test_study_document.cpp LIBS davit_study LABELS unit)
davit_add_test(NAME test_results_io SOURCES test_results_io.cpp LIBS davit_study LABELS unit)
# Results cache of the pipeline (issue 9): a small box pair, a few seconds.
davit_add_test(NAME test_pipeline_cache SOURCES test_pipeline_cache.cpp LIBS davit_study
               LABELS unit TIMEOUT 120)

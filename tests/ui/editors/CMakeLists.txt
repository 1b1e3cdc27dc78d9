davit_add_test(NAME test_editors SOURCES test_editors.cpp LIBS davit_ui LABELS gui TIMEOUT 180)

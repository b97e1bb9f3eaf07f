# Production records (issue 22): SPC by hand.
wb_unit_test(test_production SOURCES test_spc.cpp LIBS weldbench_production)

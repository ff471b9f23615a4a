if(TARGET sgraphs_eval)
  sgraphs_add_test(eval_fleet_test SOURCES fleet_report_test.cpp LIBS sgraphs_eval LABELS unit)
endif()

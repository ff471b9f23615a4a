# The monitor: its fleet model (unit) and the binary against real agents (integration).
if(TARGET sgraphs_monitor_model)
  sgraphs_add_test(monitor_model_tests SOURCES fleet_model_test.cpp LIBS sgraphs_monitor_model LABELS unit)
endif()

if(TARGET sgraphs_agent_daemon)
  sgraphs_add_test(dds_tests SOURCES validation_test.cpp LIBS sgraphs_agent_daemon LABELS unit)
endif()

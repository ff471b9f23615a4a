if(TARGET sgraphs_agent_daemon)
  sgraphs_add_test(agent_daemon_tests SOURCES config_test.cpp peer_table_test.cpp
                   LIBS sgraphs_agent_daemon LABELS unit)
endif()

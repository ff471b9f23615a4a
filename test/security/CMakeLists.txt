# DDS Security with real participants: a secured agent process against outsiders (loopback,
# domains 200-209). Needs openssl (scripts/make_pki).
if(TARGET sgraphs-agent AND TARGET sgraphs_agent_daemon)
  sgraphs_add_test(security_integration_tests SOURCES secured_fleet_test.cpp
                   LIBS sgraphs_agent_daemon nlohmann_json::nlohmann_json Threads::Threads
                   LABELS integration)
  target_include_directories(security_integration_tests PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(security_integration_tests sgraphs-agent)
endif()

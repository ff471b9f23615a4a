# Multi-process tests: real sgraphs-agent processes on loopback, one DDS domain per test.
if(TARGET sgraphs-agent)
  sgraphs_add_test(transport_integration_tests SOURCES transport_test.cpp
                   LIBS nlohmann_json::nlohmann_json Threads::Threads LABELS integration)
  target_include_directories(transport_integration_tests PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(transport_integration_tests sgraphs-agent)
endif()

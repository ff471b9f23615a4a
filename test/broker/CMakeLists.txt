sgraphs_add_test(broker_tests
  SOURCES graph_broker_test.cpp hypothesis_selection_test.cpp room_geometry_test.cpp
          look_alikes_test.cpp map_check_test.cpp
  LIBS sgraphs_broker
  LABELS unit)
target_include_directories(broker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                ${PROJECT_SOURCE_DIR}/test/descriptor)

# On simulated robots (sim/): construction_site and symmetric_corridor over five seeds, office_4's
# and large_floor's look-alikes, room content on every scenario and on the real room scans.
if(TARGET sgraphs_sim)
  sgraphs_add_test(broker_sim_tests
    SOURCES simulated_broker_test.cpp look_alike_test.cpp room_content_test.cpp
    LIBS sgraphs_broker sgraphs_sim sgraphs_cloud_io
    LABELS unit)
  target_include_directories(broker_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                      ${PROJECT_SOURCE_DIR}/test/descriptor)
endif()

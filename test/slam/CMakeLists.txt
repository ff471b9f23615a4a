if(TARGET sgraphs_slam)
  sgraphs_add_test(slam_frontend_test SOURCES frontend_test.cpp
                   LIBS sgraphs_slam nlohmann_json::nlohmann_json LABELS unit)
  sgraphs_add_test(slam_backend_test SOURCES backend_test.cpp LIBS sgraphs_slam LABELS unit)
  sgraphs_add_test(slam_keyframe_matcher_test SOURCES keyframe_matcher_test.cpp LIBS sgraphs_slam
                   LABELS unit)
  sgraphs_add_test(slam_room_mapper_test SOURCES room_mapper_test.cpp LIBS sgraphs_slam LABELS unit)
endif()
if(TARGET sgraphs_eval)
  sgraphs_add_test(slam_eval_test SOURCES eval_test.cpp LIBS sgraphs_eval LABELS unit)
  add_dependencies(slam_eval_test sgraphs-eval)
  target_compile_definitions(slam_eval_test PRIVATE SGRAPHS_EVAL_EXE="$<TARGET_FILE:sgraphs-eval>")
endif()
if(TARGET sgraphs_slam_pipeline AND TARGET sgraphs_eval)
  sgraphs_add_test(slam_e2e_test SOURCES e2e_test.cpp LIBS sgraphs_slam_pipeline sgraphs_sim sgraphs_eval
                   LABELS slam)
endif()

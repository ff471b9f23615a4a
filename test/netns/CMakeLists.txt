# Deployment tests. Deploy.Netns.*, Deploy.Fault.* and Deploy.Compose need root: construction_site
# across network namespaces (scripts/netns, scripts/launch_lan; faults injected by fault_test.py)
# and in docker compose containers (scripts/compose_test, which installs and starts what it
# needs). Each removes what it made (namespaces, containers, networks, the dockerd it started),
# also when it fails.
if(TARGET sgraphs-agent AND TARGET sgraphs-eval AND TARGET sgraphs-sim)
  set(domain 181)
  foreach(mode multicast peers discovery)
    add_test(NAME Deploy.Netns.${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/construction_site.sh ${mode} --domain ${domain}
                     --out ${CMAKE_BINARY_DIR}/deploy_test/netns_${mode})
    set_tests_properties(Deploy.Netns.${mode} PROPERTIES LABELS "deploy;integration" TIMEOUT 900
                         ENVIRONMENT SGRAPHS_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
    math(EXPR domain "${domain} + 1")
  endforeach()
  add_test(NAME Deploy.Compose
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/compose_test --out ${CMAKE_BINARY_DIR}/deploy_test/compose)
  set_tests_properties(Deploy.Compose PROPERTIES LABELS "deploy;integration" TIMEOUT 2400
                       ENVIRONMENT SGRAPHS_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  # Fault tests (fault_test.py): each mode against one fault-free run of the same scenario and
  # seed, made once by Deploy.Fault.reference (the FaultReference fixture) and shared by all.
  # Domains 230-232 (Fast DDS' port formula ends at 232); each test's namespaces carry its
  # traffic alone, and the tests run one at a time.
  set(fault_dir ${CMAKE_BINARY_DIR}/deploy_test/fault)
  set(domain 230)
  foreach(mode reference kill_restart link_down packet_loss late_joiner peer_leaves)
    add_test(NAME Deploy.Fault.${mode}
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.py ${mode} --domain ${domain}
                     --out ${fault_dir}/${mode} --ref ${fault_dir}/reference
                     --bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
    set_tests_properties(Deploy.Fault.${mode} PROPERTIES LABELS "deploy;integration" TIMEOUT 600
                         RESOURCE_LOCK netns_faults)
    if(mode STREQUAL "reference")
      set_tests_properties(Deploy.Fault.${mode} PROPERTIES FIXTURES_SETUP FaultReference)
    else()
      set_tests_properties(Deploy.Fault.${mode} PROPERTIES FIXTURES_REQUIRED FaultReference)
    endif()
    math(EXPR domain "230 + (${domain} - 229) % 3")
  endforeach()
  add_test(NAME Deploy.BadInterfaceExits3
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_interface.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/sgraphs-agent)
  set_tests_properties(Deploy.BadInterfaceExits3 PROPERTIES LABELS "deploy;integration" TIMEOUT 60)
endif()

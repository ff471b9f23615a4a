# Deployment tests. Deploy.Netns.* and Deploy.Compose need root: construction_site across
# network namespaces (scripts/netns, scripts/launch_lan) and in docker compose containers
# (scripts/compose_test, which installs and starts what it needs). Each removes what it made
# (namespaces, containers, networks, the dockerd it started), also when it fails.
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
  add_test(NAME Deploy.BadInterfaceExits3
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_interface.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/sgraphs-agent)
  set_tests_properties(Deploy.BadInterfaceExits3 PROPERTIES LABELS "deploy;integration" TIMEOUT 60)
endif()

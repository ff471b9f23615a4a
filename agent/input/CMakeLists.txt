# sgraphs_agent_input: the interface an agent consumes (SensorSource), header only, over common.
# sgraphs_agent_inputs: input.type -> source (simulator, dataset), for the programs that offer
# them; the daemon library takes a source and links neither the simulator nor this.
add_library(sgraphs_agent_input INTERFACE)
target_include_directories(sgraphs_agent_input INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_agent_input INTERFACE sgraphs_common)

add_library(sgraphs_agent_inputs source_factory.cpp)
target_link_libraries(sgraphs_agent_inputs PUBLIC sgraphs_agent_input sgraphs_agent_config
                      PRIVATE sgraphs_sim)
sgraphs_warnings(sgraphs_agent_inputs)

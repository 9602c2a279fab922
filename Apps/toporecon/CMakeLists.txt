# The command-line tool: one executable with subcommands (inspect, generate; later reconstruct).
file(GLOB toporecon_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
add_executable(toporecon ${toporecon_cli_sources})
target_link_libraries(toporecon PRIVATE TopoRecon::Logic nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel)
install(TARGETS toporecon RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

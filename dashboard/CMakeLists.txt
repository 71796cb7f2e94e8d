# saycan_dashboard: the web dashboard of a DDS domain's robots, its HTTP server and API, the
# live events, and the page, compiled in from web/.
set(SAYCAN_WEB_FILES index.html dashboard.css dashboard.js)
list(TRANSFORM SAYCAN_WEB_FILES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/web/" OUTPUT_VARIABLE web_paths)
string(REPLACE ";" "," web_names "${SAYCAN_WEB_FILES}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DFILES=${web_names}
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  DEPENDS ${web_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_web.cmake
  COMMENT "Embedding the dashboard's page")

# Debian builds cpp-httplib as a library (libcpp-httplib-dev), with the definitions its header
# must be read with: pkg-config gives both (GLOBAL: the tests use its client too).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(Threads REQUIRED)

add_library(saycan_dashboard
  listen_address.cpp
  access_token.cpp
  instruction_body.cpp
  event_stream.cpp
  world_layout.cpp
  fleet.cpp
  fleet_link.cpp
  dashboard_server.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
)
target_include_directories(saycan_dashboard PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_dashboard PUBLIC saycan_service Threads::Threads PRIVATE PkgConfig::HTTPLIB)

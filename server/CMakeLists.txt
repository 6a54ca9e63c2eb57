configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.h @ONLY)
# The web page, embedded as a raw string literal; re-read when it changes.
file(READ web/index.html CSPACE_INDEX_HTML)
# Written beside and copied only when different, so that a configure with an
# unchanged page leaves the server and the tests alone (a no-op build).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/index_html.inc.new
     "R\"cspace_html(${CSPACE_INDEX_HTML})cspace_html\"")
file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/index_html.inc.new
     ${CMAKE_CURRENT_BINARY_DIR}/generated/index_html.inc ONLY_IF_DIFFERENT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS web/index.html)

add_library(cspace_server
  src/api.cpp
  src/route_table.cpp
  src/problem.cpp
  src/json_codec.cpp
  src/json_document.cpp
  src/json_codec_3d.cpp
  src/route_support.cpp
  src/base64.cpp
  src/minkowski_2d_route.cpp
  src/cspace_2d_route.cpp
  src/plan_2d_route.cpp
  src/se2_routes.cpp
  src/minkowski_3d_route.cpp
  src/plan_3d_route.cpp
  src/json_codec_grid.cpp
  src/grid_routes.cpp
  src/scene_routes.cpp
  src/render_svg.cpp
  src/web_page.cpp
  src/scene_store.cpp
  src/scene_store_postgres.cpp
  src/cspace_cache.cpp
  src/metrics.cpp
  src/admission.cpp
  src/http_connection.cpp
  src/http_server.cpp
)
add_library(cspace::server ALIAS cspace_server)
target_include_directories(cspace_server
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_features(cspace_server PUBLIC cxx_std_20)
target_link_libraries(cspace_server
  PUBLIC cspace::planner cspace::geometry nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB Threads::Threads SQLite::SQLite3 PkgConfig::LIBPQ
  cspace_warnings)

add_executable(cspace-server src/server_main.cpp)
target_link_libraries(cspace-server PRIVATE cspace::server cspace_warnings)

add_executable(cspace src/cli_main.cpp)
target_link_libraries(cspace PRIVATE cspace::server cspace_warnings)

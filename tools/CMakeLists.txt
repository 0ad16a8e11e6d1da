# The tools (IK, ID, forward dynamics, ...) depend only on core/.
file(GLOB_RECURSE KINESIM_TOOLS_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER KINESIM_TOOLS_SOURCES EXCLUDE REGEX "/cmd/")
add_library(kinesim_tools STATIC ${KINESIM_TOOLS_SOURCES} )
target_link_libraries(kinesim_tools PUBLIC kinesim_core PRIVATE kinesim_warnings)

file(GLOB KINESIM_CMD_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd/*.cpp")
add_executable(kinesim-cmd ${KINESIM_CMD_SOURCES})
target_link_libraries(kinesim-cmd PRIVATE kinesim_tools kinesim_warnings)

# The tools (IK, ID, forward dynamics, ...) depend only on core/. Each tool is
# its own library so one tool's build does not wait on another's.
function(kinesim_tool_library name dir)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_library(${name} STATIC ${sources})
  target_link_libraries(${name} PUBLIC kinesim_tool_common ${ARGN} PRIVATE kinesim_warnings)
endfunction()

# What every tool shares: progress/cancel, setup-file dispatch, external loads
# (inverse and forward dynamics).
add_library(kinesim_tool_common STATIC setup_file.cpp external_loads.cpp)
target_include_directories(kinesim_tool_common PUBLIC "${KINESIM_SOURCE_DIR}")
target_link_libraries(kinesim_tool_common PUBLIC kinesim_core PRIVATE kinesim_warnings)

kinesim_tool_library(kinesim_tool_ik ik)
kinesim_tool_library(kinesim_tool_id id)
kinesim_tool_library(kinesim_tool_forward forward kinesim_cvode)

add_library(kinesim_tools INTERFACE)
target_link_libraries(kinesim_tools INTERFACE kinesim_tool_common)
foreach(t kinesim_tool_ik kinesim_tool_id kinesim_tool_forward)
  if(TARGET ${t})
    target_link_libraries(kinesim_tools INTERFACE ${t})
    string(TOUPPER ${t} upper)
    target_compile_definitions(kinesim_tools INTERFACE HAVE_${upper}=1)
  endif()
endforeach()

file(GLOB KINESIM_CMD_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd/*.cpp")
add_executable(kinesim-cmd ${KINESIM_CMD_SOURCES})
target_link_libraries(kinesim-cmd PRIVATE kinesim_tools kinesim_warnings)

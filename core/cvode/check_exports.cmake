# cmake -DNM=<nm> -DLIBRARY=<.so> -DARCHIVES=<a.a|b.a> -P check_exports.cmake
# Fails if LIBRARY's dynamic symbol table defines a symbol that one of the
# ARCHIVES defines, or anything that is neither ours (kinesim::cvode), a C++
# standard library instantiation, nor a linker-made marker.

function(defined_symbols out)
  execute_process(COMMAND "${NM}" ${ARGN} OUTPUT_VARIABLE text RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} ${ARGN} failed: ${err}")
  endif()
  # Lines look like "0000000000001234 T name"; skip undefined ("U") ones; "u" is a unique global, defined.
  string(REGEX MATCHALL "[0-9a-fA-F]+ [A-TV-Za-z] [^\n]+" lines "${text}")
  set(names "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[0-9a-fA-F]+ . " "" name "${line}")
    list(APPEND names "${name}")
  endforeach()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

defined_symbols(exported -D --defined-only "${LIBRARY}")
string(REPLACE "|" ";" archives "${ARCHIVES}")
set(sundials "")
foreach(archive IN LISTS archives)
  defined_symbols(names -g --defined-only "${archive}")
  list(APPEND sundials ${names})
endforeach()
list(LENGTH sundials sundials_count)
if(sundials_count EQUAL 0)
  message(FATAL_ERROR "no symbols read from ${ARCHIVES}")
endif()

set(leaked "")
set(foreign "")
foreach(name IN LISTS exported)
  list(FIND sundials "${name}" index)
  if(NOT index EQUAL -1)
    list(APPEND leaked "${name}")
  elseif(NOT name MATCHES "^_ZN?K?7kinesim5cvode|^_ZT[VIS]N7kinesim5cvode|^_Z[NTZ]?[VIS]?K?N?St|^_ZN?K?9__gnu_cxx|^_(init|fini|edata|end)$|^__bss_start$")
    list(APPEND foreign "${name}")
  endif()
endforeach()
if(leaked OR foreign)
  message(FATAL_ERROR "${LIBRARY} exports symbols it must not:\n"
                      "  from SUNDIALS: ${leaked}\n  not ours: ${foreign}")
endif()
list(LENGTH exported exported_count)
message(STATUS "${LIBRARY}: ${exported_count} exported symbols, none of SUNDIALS' ${sundials_count}")

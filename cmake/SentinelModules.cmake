# One library target per module folder (docs/architecture.md). Each module keeps its public
# headers in src/<module>/include/sentinel/, and that folder is on the include path only of
# the module itself and of the modules that link it: an include of a module above (or beside)
# fails to compile. Private headers sit beside the sources and are included by bare name.
#
#   sentinel_module(NAME SOURCES a.cpp ... DEPENDS lower modules ... PUBLIC_LIBS ... PRIVATE_LIBS ...)
#
# DEPENDS names the modules this one may use (linked PUBLIC: a module's headers may include
# theirs). Every module's declared dependencies are recorded for the layering test
# (tests/layering), which reads every include of src/ and fails on one the layers do not allow.

function(sentinel_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  set(target sentinel_${name})
  add_library(${target} STATIC ${M_SOURCES})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(dependency IN LISTS M_DEPENDS)
    target_link_libraries(${target} PUBLIC sentinel_${dependency})
  endforeach()
  target_link_libraries(${target} PUBLIC ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  # One precompiled header for every library module (they share their compile options).
  get_property(pch_owner GLOBAL PROPERTY SENTINEL_PCH_OWNER)
  if(pch_owner)
    target_precompile_headers(${target} REUSE_FROM ${pch_owner})
  else()
    target_precompile_headers(${target} PRIVATE ${SENTINEL_COMMON_PCH})
    set_property(GLOBAL PROPERTY SENTINEL_PCH_OWNER ${target})
  endif()
  set_property(GLOBAL APPEND PROPERTY SENTINEL_MODULES ${name})
  set_property(GLOBAL PROPERTY SENTINEL_MODULE_DEPENDS_${name} "${M_DEPENDS}")
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name}/include/sentinel
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# Writes the declared layers as JSON (module: its direct dependencies) for the layering test.
function(sentinel_write_layers path)
  get_property(modules GLOBAL PROPERTY SENTINEL_MODULES)
  set(text "{\n")
  set(first TRUE)
  foreach(name IN LISTS modules)
    get_property(dependencies GLOBAL PROPERTY SENTINEL_MODULE_DEPENDS_${name})
    set(items "")
    foreach(d IN LISTS dependencies)
      if(items)
        string(APPEND items ", ")
      endif()
      string(APPEND items "\"${d}\"")
    endforeach()
    if(NOT first)
      string(APPEND text ",\n")
    endif()
    set(first FALSE)
    string(APPEND text "  \"${name}\": [${items}]")
  endforeach()
  string(APPEND text "\n}\n")
  file(WRITE ${path} "${text}")
endfunction()

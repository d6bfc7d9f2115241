add_subdirectory(common)
set(TIKI_SERVICES sim vision referee worldmodel passsearch decision skills radio launch topic
    CACHE STRING "services to build")
foreach(svc ${TIKI_SERVICES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${svc}/CMakeLists.txt)
    add_subdirectory(${svc})
  endif()
endforeach()

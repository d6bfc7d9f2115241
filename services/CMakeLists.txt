add_subdirectory(common)
foreach(svc sim vision referee worldmodel passsearch decision skills radio launch topic gc record stats viewer)
  add_subdirectory(${svc})
endforeach()

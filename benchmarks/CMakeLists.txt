# Benchmarks: run time against error for every solver. Each module keeps its own folder here;
# they are built with the project and run by hand (see README.md), never by the default tests.
foreach(module fe reduction mbd sph coupling)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

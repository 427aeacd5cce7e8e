# A downstream project built against the *installed* errt package: all it writes is find_package + errt::errt.
cmake_minimum_required(VERSION 3.25)
project(errt_consumer LANGUAGES CXX)

find_package(errt CONFIG REQUIRED)

add_executable(errt_consumer main.cpp)
target_link_libraries(errt_consumer PRIVATE errt::errt)

# Every installed header compiles on its own, and twice in a row (its include guard), with nothing but
# errt::errt: one translation unit per header. A header that needs another include first, or one that is not
# installed (e.g. a private header of the sources), fails this build.
get_target_property(include_dirs errt::errt INTERFACE_INCLUDE_DIRECTORIES)
list(REMOVE_DUPLICATES include_dirs)
set(headers)
foreach(dir IN LISTS include_dirs)
  if(EXISTS "${dir}/errt")
    file(GLOB_RECURSE found RELATIVE "${dir}" "${dir}/errt/*.h")
    list(APPEND headers ${found})
  endif()
endforeach()
list(REMOVE_DUPLICATES headers)
list(LENGTH headers header_count)
if(header_count EQUAL 0)
  message(FATAL_ERROR "no installed errt header found in: ${include_dirs}")
endif()
set(units)
foreach(header IN LISTS headers)
  string(MAKE_C_IDENTIFIER "${header}" name)
  set(unit "${CMAKE_CURRENT_BINARY_DIR}/headers/${name}.cpp")
  file(CONFIGURE OUTPUT "${unit}" CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND units "${unit}")
endforeach()
add_library(errt_consumer_headers OBJECT ${units})
target_link_libraries(errt_consumer_headers PRIVATE errt::errt)
message(STATUS "errt_consumer: ${header_count} installed headers, each compiled on its own")

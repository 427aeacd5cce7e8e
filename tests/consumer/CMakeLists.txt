# A downstream project built against the *installed* errt package: all it writes is find_package + errt::errt.
cmake_minimum_required(VERSION 3.25)
project(errt_consumer LANGUAGES CXX)

find_package(errt CONFIG REQUIRED)

add_executable(errt_consumer main.cpp)
target_link_libraries(errt_consumer PRIVATE errt::errt)

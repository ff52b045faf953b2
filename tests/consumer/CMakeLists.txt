# A user's robot code: finds the installed gaittrust and links gaittrust::core.
cmake_minimum_required(VERSION 3.25)
project(gaittrust_consumer LANGUAGES C CXX)
find_package(gaittrust REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gaittrust::core)

# A downstream project, as a user writes one: it knows rasterpipe only through its installed
# package config (tests/packaging/install_consumer.sh configures it against an install prefix).
cmake_minimum_required(VERSION 3.25)
project(rasterpipe_consumer LANGUAGES CXX)

# CONSUMER_COMPONENTS: the components asked for (the test asks for `compare`, and for one
# that does not exist, which must fail).
set(CONSUMER_COMPONENTS "" CACHE STRING "components of rasterpipe to require")
if(CONSUMER_COMPONENTS)
  find_package(rasterpipe 0.1 CONFIG REQUIRED COMPONENTS ${CONSUMER_COMPONENTS})
  if("compare" IN_LIST CONSUMER_COMPONENTS AND NOT TARGET rasterpipe::compare)
    message(FATAL_ERROR "COMPONENTS compare found, but no target rasterpipe::compare")
  endif()
else()
  find_package(rasterpipe 0.1 CONFIG REQUIRED)
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rasterpipe::rasterpipe)

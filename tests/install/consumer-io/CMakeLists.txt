# A consumer of pkmfe::io: asks for the io component explicitly.
cmake_minimum_required(VERSION 3.20)
project(pkmfe_consumer_io LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(pkmfe CONFIG REQUIRED COMPONENTS io)
add_executable(consumer_io main.cpp)
target_link_libraries(consumer_io PRIVATE pkmfe::io)

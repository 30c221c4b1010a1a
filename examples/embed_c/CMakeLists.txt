# SPDX-License-Identifier: MIT
# The PVTOL flat_bs law in a 1 kHz loop, in C99 (main.c). Copy this folder and point
# LAWGEN_C99_DIR at your generated C headers (lawgen generate --lang c99 SPEC --out DIR):
#   cmake -S . -B build -DLAWGEN_C99_DIR=/path/to/generated/c99 && cmake --build build && build/embed_c
cmake_minimum_required(VERSION 3.16)
project(embed_c LANGUAGES C)

set(LAWGEN_C99_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../generated/c99" CACHE PATH
    "folder of the generated C99 headers (pvtol/plant.h, pvtol/laws/flat_bs.h)")

add_executable(embed_c main.c)
set_target_properties(embed_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_include_directories(embed_c PRIVATE ${LAWGEN_C99_DIR})
target_compile_options(embed_c PRIVATE -Wall -Wextra -Werror -pedantic)
target_link_libraries(embed_c PRIVATE m)

find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(runtime)
add_subdirectory(generator)
add_subdirectory(plants)
add_subdirectory(smoke)

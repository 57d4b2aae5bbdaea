# support/: the lowest layer, below core: process and file services (atomic writes,
# memory policy) shared by cli/ and server/. core/ does not use it: core does no I/O.
add_library(setplay_support STATIC
  src/files.cpp
  src/memory.cpp)
target_include_directories(setplay_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(setplay_support PRIVATE setplay_warnings)

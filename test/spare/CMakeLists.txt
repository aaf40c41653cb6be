# SPARE invariants (issue 3): one binary per area.
foreach(area skeleton graph costs annealer io coverage descents)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${area}.cpp)
    centibots_add_test(test_spare_${area} SOURCES test_${area}.cpp DEPS centibots::spare LABELS spare)
  endif()
endforeach()
# The resumed descents are internal to the annealer (spare/src/descents.hpp).
target_include_directories(test_spare_descents PRIVATE ${PROJECT_SOURCE_DIR}/spare/src)

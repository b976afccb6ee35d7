# Helpers shared by every layer's CMakeLists.txt.

# Compiler warnings for the project's own code (third-party headers come in as SYSTEM through their
# imported targets, so they do not count).
add_library(rigidcal_warnings INTERFACE)
target_compile_options(rigidcal_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wimplicit-fallthrough
  # GCC 12's libstdc++ raises false -Wrestrict warnings on ordinary std::string concatenation at -O3
  # (GCC bug 105651, fixed in GCC 13); Debian 12 ships GCC 12.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>
  $<$<BOOL:${RIGIDCAL_WERROR}>:-Werror>)

# The source revision, regenerated at every build (not only at configure time), so that every
# result file records the commit it was made by. Written only when it changes, so it rebuilds nothing
# otherwise.
set(RIGIDCAL_REVISION_FILE ${PROJECT_BINARY_DIR}/generated/rigidcal_revision.cc)
add_custom_target(rigidcal_revision_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${RIGIDCAL_REVISION_FILE}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteRevision.cmake
  BYPRODUCTS ${RIGIDCAL_REVISION_FILE}
  COMMENT "Stamping the source revision")

# rigidcal_library(NAME SOURCES ... DEPENDS ...): a layer's library target rigidcal_NAME with alias
# rigidcal::NAME. Headers are included as "NAME/header.h" from the repository root.
function(rigidcal_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(rigidcal_${name} STATIC ${ARG_SOURCES})
  add_library(rigidcal::${name} ALIAS rigidcal_${name})
  target_include_directories(rigidcal_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(rigidcal_${name} PUBLIC ${ARG_PUBLIC_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS}
                        rigidcal_warnings)
  set_target_properties(rigidcal_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set_property(GLOBAL APPEND PROPERTY RIGIDCAL_LIBRARY_TARGETS rigidcal_${name})
endfunction()

# rigidcal_test(NAME SOURCES ... DEPENDS ... LABELS L): a GoogleTest executable registered with
# ctest; each test case becomes a ctest test carrying the label L (unit, sim, accuracy, cli).
function(rigidcal_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPENDS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  # Under the sanitizers a test runs several times slower (the camera pipeline's pose test took
  # over 300 s under ASan on a loaded 2-core machine): its limit grows with it.
  if(RIGIDCAL_SANITIZE)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * 4")
  endif()
  # One label per test executable: gtest_discover_tests flattens a list of labels into separate
  # property arguments (CMake 3.25), so a second label would be read as a property name.
  list(LENGTH ARG_LABELS label_count)
  if(NOT label_count EQUAL 1)
    message(FATAL_ERROR "rigidcal_test(${name}): give exactly one label, not '${ARG_LABELS}'")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  # rigidcal_tests_LABEL builds every test executable of a label (and what they run), so that a
  # build can be limited to the tests it will run (the sanitized build of .ci/run).
  if(NOT TARGET rigidcal_tests_${ARG_LABELS})
    add_custom_target(rigidcal_tests_${ARG_LABELS})
  endif()
  add_dependencies(rigidcal_tests_${ARG_LABELS} ${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main rigidcal_warnings)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${ARG_LABELS} TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# Every labs/NN-name/lab.cpp is a lab; nothing here lists them by hand.
file(GLOB lab_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]-*/lab.cpp)
# An object library, so each lab's static registration is linked in, never
# dropped the way an unused member of a static archive would be.
add_library(texmap_labs OBJECT ${lab_sources})
target_compile_options(texmap_labs PRIVATE ${TEXMAP_WARNINGS})
target_link_libraries(texmap_labs PUBLIC texmap_framework)
if(TEXMAP_HAVE_TESTS)
  add_subdirectory(tests)
endif()

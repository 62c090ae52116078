# The Blender add-on as the zip that Blender's Preferences > Add-ons > Install takes
# (build/blender/skinpose_addon.zip; installed to share/skinpose/blender/).
set(addon_files __init__.py)
set(SKINPOSE_ADDON_ZIP ${CMAKE_CURRENT_BINARY_DIR}/skinpose_addon.zip)
set(SKINPOSE_ADDON_ZIP ${SKINPOSE_ADDON_ZIP} PARENT_SCOPE)

# Blender reads bl_info without running the file, so its version is a literal: it must be
# the project's, or the build stops here.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS skinpose_addon/__init__.py)
file(READ skinpose_addon/__init__.py addon_init)
string(REGEX MATCH "\"version\": \\(([0-9]+), ([0-9]+), ([0-9]+)\\)" addon_version "${addon_init}")
if(NOT "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}" STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "blender/skinpose_addon/__init__.py: bl_info's version is (${CMAKE_MATCH_1}, ${CMAKE_MATCH_2}, ${CMAKE_MATCH_3}), "
                      "the project's is ${PROJECT_VERSION} (CMakeLists.txt): set both")
endif()

set(addon_sources)
set(addon_members)
foreach(file IN LISTS addon_files)
  list(APPEND addon_sources ${CMAKE_CURRENT_SOURCE_DIR}/skinpose_addon/${file})
  list(APPEND addon_members skinpose_addon/${file})
endforeach()
add_custom_command(OUTPUT ${SKINPOSE_ADDON_ZIP}
                   COMMAND ${CMAKE_COMMAND} -E tar cf ${SKINPOSE_ADDON_ZIP} --format=zip ${addon_members}
                   WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DEPENDS ${addon_sources} VERBATIM)
add_custom_target(skinpose_addon_zip ALL DEPENDS ${SKINPOSE_ADDON_ZIP})

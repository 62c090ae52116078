# `cmake --install build --prefix P` (docs/install.md): the binaries, the libraries with their
# headers and CMake package, pkg-config's skinpose.pc, the Python module and the shipped files
# (models, the page, the bundled examples, the Blender add-on's zip) in P/share/skinpose, where
# the binaries and the module look for them (src/skinpose/util/install_layout.h).
# Three components, one per Debian package (cmake/SkinposePackaging.cmake):
#   skinpose           the `skinpose` binary, the Python module, the shipped files;
#   skinpose-dev       headers, static libraries, the CMake package and skinpose.pc;
#   skinpose-training  `skinpose-networks` (eval, train, upgrade-model), which needs LibTorch.
include(CMakePackageConfigHelpers)
set(SKINPOSE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/skinpose)
set(SKINPOSE_INSTALL_SHAREDIR ${CMAKE_INSTALL_DATADIR}/skinpose)

install(TARGETS skinpose_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT skinpose)
install(TARGETS skinpose_networks RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT skinpose-training)

# The libraries, exported as skinpose::NAME; skinpose::skinpose and skinpose::training are
# what users link (src/skinpose/CMakeLists.txt).
set(inference_libraries skinpose_util skinpose_mesh skinpose_io skinpose_rig skinpose_forward skinpose_infer skinpose_inference)
set(training_libraries skinpose_body skinpose_data skinpose_nn skinpose_train skinpose_runtime skinpose_training)
foreach(library IN LISTS inference_libraries training_libraries)
  string(REGEX REPLACE "^skinpose_" "" export_name ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${export_name})
endforeach()
set_target_properties(skinpose_inference PROPERTIES EXPORT_NAME skinpose)
install(TARGETS ${inference_libraries} EXPORT skinposeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT skinpose-dev)
install(TARGETS ${training_libraries} EXPORT skinposeTrainingTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT skinpose-dev)
install(EXPORT skinposeTargets NAMESPACE skinpose:: DESTINATION ${SKINPOSE_INSTALL_CMAKEDIR} COMPONENT skinpose-dev)
install(EXPORT skinposeTrainingTargets NAMESPACE skinpose:: DESTINATION ${SKINPOSE_INSTALL_CMAKEDIR} COMPONENT skinpose-dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/skinpose/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skinpose COMPONENT skinpose-dev
        FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/skinpose/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/skinpose COMPONENT skinpose-dev)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/skinposeConfig.cmake.in ${PROJECT_BINARY_DIR}/skinposeConfig.cmake
                              INSTALL_DESTINATION ${SKINPOSE_INSTALL_CMAKEDIR} PATH_VARS SKINPOSE_INSTALL_SHAREDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/skinposeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/skinposeConfig.cmake ${PROJECT_BINARY_DIR}/skinposeConfigVersion.cmake
        DESTINATION ${SKINPOSE_INSTALL_CMAKEDIR} COMPONENT skinpose-dev)
# The .pc file finds its prefix from its own folder, so that a moved prefix still works.
file(RELATIVE_PATH SKINPOSE_PC_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/skinpose.pc.in ${PROJECT_BINARY_DIR}/skinpose.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/skinpose.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT skinpose-dev)

# The shipped files.
install(FILES ${PROJECT_SOURCE_DIR}/models/skinpose.pt ${PROJECT_SOURCE_DIR}/models/skinpose-quadruped.pt
        DESTINATION ${SKINPOSE_INSTALL_SHAREDIR}/models COMPONENT skinpose)
install(DIRECTORY ${PROJECT_BINARY_DIR}/apps/skinpose/web/ DESTINATION ${SKINPOSE_INSTALL_SHAREDIR}/web COMPONENT skinpose)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION ${SKINPOSE_INSTALL_SHAREDIR}/examples COMPONENT skinpose)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT skinpose)
if(TARGET skinpose_addon_zip)
  install(FILES ${SKINPOSE_ADDON_ZIP} DESTINATION ${SKINPOSE_INSTALL_SHAREDIR}/blender COMPONENT skinpose)
endif()
# Debian's Python 3 looks in PREFIX/lib/python3.X/dist-packages for /usr and /usr/local alike.
if(SKINPOSE_BUILD_PYTHON)
  set(SKINPOSE_INSTALL_PYTHONDIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
      CACHE STRING "where the Python module is installed, below the prefix")
  install(TARGETS skinpose_python LIBRARY DESTINATION ${SKINPOSE_INSTALL_PYTHONDIR} COMPONENT skinpose)
endif()

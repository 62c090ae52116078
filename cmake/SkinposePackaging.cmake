# `cpack -G DEB` in the build folder writes one Debian package per install component
# (cmake/SkinposeInstall.cmake), named skinpose_VERSION_amd64.deb and so on. Their
# dependencies are Debian's package names: dpkg-shlibdeps reads them off the binaries, so
# LibTorch's come only with skinpose-training.
set(CPACK_PACKAGE_NAME skinpose)
set(CPACK_PACKAGE_VENDOR skinpose)
set(CPACK_PACKAGE_CONTACT "skinpose developers <skinpose@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Pose transfer between character meshes, and automatic rigging")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_COMPONENTS_ALL skinpose skinpose-dev skinpose-training)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)  # xz takes ten times longer on the models, for 3 % less
set(CPACK_DEBIAN_SKINPOSE_PACKAGE_NAME skinpose)
# The networks' matrix products open the system BLAS at run time (forward/blas_gemm.cpp).
set(CPACK_DEBIAN_SKINPOSE_PACKAGE_DEPENDS "libopenblas0-pthread | libblas3, python3-numpy")
set(CPACK_DEBIAN_SKINPOSE_PACKAGE_RECOMMENDS "skinpose-training")
set(CPACK_DEBIAN_SKINPOSE_PACKAGE_SUGGESTS "blender")
set(CPACK_DEBIAN_SKINPOSE_DESCRIPTION "skinpose: pose transfer between character meshes, and automatic rigging
 Moves the pose of one 3D character mesh onto another without vertex correspondence, and rigs
 any humanoid mesh with 24 joints and sparse skinning weights. The command line, the Python
 module, the HTTP server's page, the Blender add-on and the shipped models.")
set(CPACK_DEBIAN_SKINPOSE-DEV_PACKAGE_NAME skinpose-dev)
set(CPACK_DEBIAN_SKINPOSE-DEV_PACKAGE_DEPENDS
    "skinpose (= ${PROJECT_VERSION}), libeigen3-dev, libfmt-dev, nlohmann-json3-dev, libtinygltf-dev, libassimp-dev, libmeshoptimizer-dev, libzip-dev, zlib1g-dev")
set(CPACK_DEBIAN_SKINPOSE-DEV_PACKAGE_SUGGESTS "libtorch-dev")
set(CPACK_DEBIAN_SKINPOSE-DEV_DESCRIPTION "skinpose: C++ headers, static libraries and CMake package
 find_package(skinpose CONFIG) gives skinpose::skinpose (inference, no LibTorch) and, with
 COMPONENTS training, skinpose::training (LibTorch); pkg-config's skinpose.pc as well.")
set(CPACK_DEBIAN_SKINPOSE-TRAINING_PACKAGE_NAME skinpose-training)
set(CPACK_DEBIAN_SKINPOSE-TRAINING_PACKAGE_DEPENDS "skinpose (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_SKINPOSE-TRAINING_DESCRIPTION "skinpose: the commands that need LibTorch (eval, train, upgrade-model)
 skinpose hands them to skinpose-networks, which this package installs beside it.")
include(CPack)

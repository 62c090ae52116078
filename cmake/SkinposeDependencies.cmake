# Every dependency is a Debian 12 package (scripts/setup.sh installs them by name).
find_package(Torch REQUIRED)          # libtorch-dev
find_package(Eigen3 3.4 REQUIRED NO_MODULE)  # libeigen3-dev
find_package(TinyGLTF REQUIRED)       # libtinygltf-dev (shared library build)
find_package(assimp REQUIRED)         # libassimp-dev
find_package(nlohmann_json 3.11 REQUIRED)  # nlohmann-json3-dev
find_package(fmt REQUIRED)            # libfmt-dev
find_package(CLI11 REQUIRED)          # libcli11-dev
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)           # zlib1g-dev (MakeHuman's .target.gz)
# libzip-dev (.npz archives). Its CMake config wants the zipcmp tools, which Debian ships
# separately, so it is found through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(meshoptimizer REQUIRED)  # libmeshoptimizer-dev
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # libcpp-httplib-dev (skinpose serve)
if(SKINPOSE_BUILD_TESTS)
  find_package(GTest REQUIRED)        # libgtest-dev, libgmock-dev
endif()
if(SKINPOSE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)    # libbenchmark-dev
endif()
if(SKINPOSE_BUILD_PYTHON)
  # Debian's own Python (the one Blender 3.4 runs), even where another python3 comes first on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 REQUIRED CONFIG)  # pybind11-dev, python3-dev
endif()

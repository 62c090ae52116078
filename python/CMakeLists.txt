# `import skinpose` (pybind11-dev): the module lands in build/python/, so that
# PYTHONPATH=build/python python3 -c "import skinpose" works after scripts/setup.sh.
# pybind11 and Python are found in cmake/SkinposeDependencies.cmake.
pybind11_add_module(skinpose_python MODULE skinpose_module.cpp)
set_target_properties(skinpose_python PROPERTIES OUTPUT_NAME skinpose LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# Inference only, without LibTorch: `import skinpose` loads no LibTorch (docs/startup.md).
target_link_libraries(skinpose_python PRIVATE skinpose_infer)
target_compile_definitions(skinpose_python PRIVATE SKINPOSE_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/models/skinpose.pt")
skinpose_enable_warnings(skinpose_python)

# libFuzzer targets, one per reader (issue 14 §1; docs/reliability.md). Built only by
# scripts/fuzz.sh, in build-fuzz/ with clang and -fsanitize=fuzzer-no-link,address,undefined
# on everything, so that our libraries are instrumented too.
set(skinpose_fuzz_targets obj ply off glb gltf assimp npz bvh morph_target mhskel mhw model_file rig_json pair_manifest pmd psa)
foreach(target IN LISTS skinpose_fuzz_targets)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE skinpose_forward skinpose_data)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE skinpose_forward skinpose_data)

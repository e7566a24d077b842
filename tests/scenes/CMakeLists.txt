# Scene tests (issue 4). Included from tests/CMakeLists.txt with add_subdirectory(scenes).
add_test(NAME scenes_match_generator COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/scenegen/generate.py --check)
add_test(NAME scenes_generator_unit COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/scenes/test_scenegen.py)
# Needs Node.js and, on the first run, the npm registry (installs gltf-validator into build/node-validator/);
# without them the script exits 77 and ctest shows the test as skipped.
add_test(NAME scenes_gltf_validator COMMAND bash ${PROJECT_SOURCE_DIR}/tools/scenegen/validate.sh)
set_tests_properties(scenes_gltf_validator PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
set_tests_properties(scenes_match_generator scenes_generator_unit scenes_gltf_validator PROPERTIES LABELS fast)

# Render tests (figures and reports), run by ctest: a fixture makes one output folder of each kind with
# --plot, then node's test runner checks the figures (test_figures.mjs) and loads the reports in headless
# Chromium (test_report_browser.mjs; skipped, exit 77, only when /usr/bin/chromium is absent).
# Screenshots: ${PROJECT_BINARY_DIR}/test_artifacts/render/.
find_program(LGSIM_NODE node)
set(_out ${PROJECT_BINARY_DIR}/test_artifacts/render/outputs)
set(_art ${PROJECT_BINARY_DIR}/test_artifacts/render)
add_test(NAME render_outputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_outputs.sh $<TARGET_FILE:lgsim> ${PROJECT_SOURCE_DIR} ${_out})
set_tests_properties(render_outputs PROPERTIES FIXTURES_SETUP render_outputs TIMEOUT 300)
if(LGSIM_NODE)
  add_test(NAME render_figures COMMAND ${LGSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/test_figures.mjs)
  add_test(NAME render_report_browser COMMAND ${LGSIM_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/test_report_browser.mjs)
  set_tests_properties(render_figures render_report_browser PROPERTIES
    FIXTURES_REQUIRED render_outputs TIMEOUT 300
    ENVIRONMENT "LGSIM_RENDER_OUT=${_out};LGSIM_WEB_MODULES=${LGSIM_WEB_DIR}/node_modules;LGSIM_ARTIFACTS=${_art}")
  set_tests_properties(render_report_browser PROPERTIES SKIP_RETURN_CODE 77)
else()
  message(WARNING "node not found (scripts/install_deps.sh installs nodejs): the render tests are not registered")
endif()

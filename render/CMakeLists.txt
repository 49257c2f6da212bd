# Layer 5, render: figures drawn by gnuplot scripts in this folder (render/*.gp) and the self-contained
# report (render/web/: template, script, style), called by `lgsim plot` and the commands' --plot.
add_library(lgsim_render STATIC
  csv_table.cpp
  figures.cpp
  plots.cpp
  report.cpp
)
lgsim_layer(lgsim_render)
target_link_libraries(lgsim_render PUBLIC lgsim_scenarios nlohmann_json::nlohmann_json)

# The report's chart library (uPlot) and the browser test's driver (playwright-core) come from the npm
# registry, pinned by render/web/package-lock.json, installed into the build tree (never into git) with
# `npm ci`. A tree that already has them is not touched again (no network); without npm, or offline on a
# fresh tree, the build goes on and the reports say that they have no zoomable plots.
set(LGSIM_WEB_DIR ${PROJECT_BINARY_DIR}/web)
set(LGSIM_WEB_VENDOR_DIR ${LGSIM_WEB_DIR}/node_modules/uplot/dist)
set(LGSIM_WEB_DIR ${LGSIM_WEB_DIR} PARENT_SCOPE)
configure_file(web/package.json ${LGSIM_WEB_DIR}/package.json COPYONLY)
configure_file(web/package-lock.json ${LGSIM_WEB_DIR}/package-lock.json COPYONLY)
find_program(LGSIM_NPM npm)
set(_lock ${PROJECT_SOURCE_DIR}/render/web/package-lock.json)
file(SHA256 ${_lock} _lock_hash)
set(_stamp ${LGSIM_WEB_DIR}/node_modules/.lgsim-lock-${_lock_hash})
if(NOT EXISTS ${_stamp})
  if(LGSIM_NPM)
    message(STATUS "render: npm ci in ${LGSIM_WEB_DIR} (uPlot, playwright-core)")
    execute_process(COMMAND ${LGSIM_NPM} ci --no-audit --no-fund --prefer-offline --loglevel=error
                    WORKING_DIRECTORY ${LGSIM_WEB_DIR} RESULT_VARIABLE _npm_rc OUTPUT_QUIET)
    if(_npm_rc EQUAL 0)
      file(TOUCH ${_stamp})
    else()
      message(WARNING "render: npm ci failed (${_npm_rc}): reports will have no zoomable plots and the browser test will fail")
    endif()
  else()
    message(WARNING "render: npm not found (scripts/install_deps.sh installs it): reports will have no zoomable plots")
  endif()
endif()
target_compile_definitions(lgsim_render PRIVATE LGSIM_WEB_VENDOR_DIR="${LGSIM_WEB_VENDOR_DIR}")

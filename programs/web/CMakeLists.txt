# The browser editor: bundled by esbuild into the build tree's share/setplay/web (served
# by `setplay serve`, installed as PREFIX/share/setplay/web),
# unit tests with node --test, browser tests with playwright-core and Debian's Chromium.
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(WARNING "node not found: the web editor is not built or tested (run tools/scripts/setup.sh)")
  return()
endif()

# The modules the bundle read come back from esbuild as a depfile: no source list to keep.
set(WEB_DIST ${SETPLAY_DATA_DIR}/web)
add_custom_command(
  OUTPUT ${WEB_DIST}/app.js ${WEB_DIST}/index.html ${WEB_DIST}/style.css ${WEB_DIST}/app.js.gz
         ${WEB_DIST}/app.js.br
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${WEB_DIST} ${CMAKE_CURRENT_BINARY_DIR}/web_bundle.d
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
          ${CMAKE_CURRENT_SOURCE_DIR}/src/main.js
  DEPFILE ${CMAKE_CURRENT_BINARY_DIR}/web_bundle.d
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  COMMENT "Bundling the web editor into ${WEB_DIST}"
  VERBATIM)
add_custom_target(web_bundle ALL DEPENDS ${WEB_DIST}/app.js)
install(DIRECTORY ${WEB_DIST}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/setplay/web)

if(NOT SETPLAY_BUILD_TESTS)
  return()
endif()

add_test(NAME web_unit COMMAND ${NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/tests/unit/)
# Label `web`: JavaScript and browser tests, to leave out by label (docs/testing.md).
set_tests_properties(web_unit PROPERTIES LABELS web)

if(TARGET setplay)
  # One browser test: NAME, its script in tests/browser/, its timeout in seconds. Each
  # starts `setplay serve` on loopback and drives Chromium (docs/testing.md).
  function(setplay_browser_test name script timeout)
    add_test(NAME ${name}
      COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser/${script}
        --setplay $<TARGET_FILE:setplay> --web ${WEB_DIST} --artifacts ${CMAKE_BINARY_DIR}/test-artifacts)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} LABELS web)
  endfunction()
  setplay_browser_test(web_browser run.mjs 300)
  # Every draggable thing at realistic mouse event rates (issue 11).
  setplay_browser_test(web_drag drag.mjs 600)
  # Smaller windows, the step graph, conflicts, downloads, a server that goes away (issue 11).
  setplay_browser_test(web_ui ui.mjs 300)
  # A pass-then-shoot drawn in at most 12 user actions, previewed to finished (issue 11).
  setplay_browser_test(web_authoring authoring.mjs 300)
  # The preview player: condition bands, the outcome at its cycle, the ball's trail, the
  # out-of-step ring (issues 10 and 11).
  setplay_browser_test(web_player player.mjs 300)
  # One undo history over the setplay and the scenario: drags, adds, undo and redo in order (issue 8).
  setplay_browser_test(web_undo undo.mjs 300)
  # The Evaluate panel: run with progress, cancel, chart and funnel, a failed trial in the preview (issue 9).
  setplay_browser_test(web_eval eval.mjs 300)
  # The formation editor: a home, region corners and an attraction handle dragged at 16 ms, the ball and its targets, priority, save, undo, conflicts (issue 14).
  setplay_browser_test(web_formation formation.mjs 300)
  # The page under its CSP, not framed by another loopback origin, its token cookie, a file too large to save (issue 23).
  setplay_browser_test(web_security security.mjs 300)
  # What a new user tripped on: arrow keys, a saved copy, the server back, strategy files (issue 26).
  setplay_browser_test(web_findings findings.mjs 300)
  # programs/web/tests/browser/real_trial.mjs needs a real rcssserver: programs/helios_player registers it (label rcss).
endif()

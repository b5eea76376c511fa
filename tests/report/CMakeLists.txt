# `brepscope report` in headless Chromium (selenium + chromedriver), with Debian's
# interpreter, which has python3-selenium; the test skips itself, saying so, where the
# browser cannot start.
find_program(BREPSCOPE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(BREPSCOPE_SYSTEM_PYTHON AND TARGET brepscope)
  add_test(NAME "report: browser"
           COMMAND ${BREPSCOPE_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider -rs
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_report_browser.py)
  set_tests_properties("report: browser" PROPERTIES
    ENVIRONMENT "BREPSCOPE_SOURCE_DIR=${PROJECT_SOURCE_DIR};BREPSCOPE_EXE=$<TARGET_FILE:brepscope>"
    SKIP_REGULAR_EXPRESSION "BROWSER SKIPPED"
    TIMEOUT 300)
else()
  message(STATUS "report browser test not registered (no /usr/bin/python3 or no CLI)")
endif()

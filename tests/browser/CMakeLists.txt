# The reviewer's page in a real browser: headless Chromium driven by
# Selenium (Debian's chromium, chromium-driver, python3-selenium and
# python3-pil, installed by tools/setup-deps.sh), against `gooch review`.
# Debian's own python3: the modules are Debian packages, which another
# python3 earlier on PATH (pyenv, a venv) does not see. A missing piece
# skips (exit 77) on a developer's machine and fails under CI=true.
find_program(GOOCH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GOOCH_SYSTEM_PYTHON)
  set(GOOCH_SYSTEM_PYTHON python3)
endif()
add_test(NAME browser.review
         COMMAND ${GOOCH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/review_test.py $<TARGET_FILE:gooch>)
set_tests_properties(browser.review PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 300
  ENVIRONMENT "MESA_SHADER_CACHE_DIR=${PROJECT_BINARY_DIR}/mesa-shader-cache")

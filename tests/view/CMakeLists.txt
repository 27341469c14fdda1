# The viewer pages: their data, and the page opened in a real browser (Debian's chromium,
# headless; tools/deps.sh installs it, and the browser tests skip, saying so, without it).
find_program(NIDPLAN_CHROMIUM NAMES chromium chromium-browser DOC "a Chromium for the browser tests")
find_package(ZLIB REQUIRED)

nidplan_test(test_view_trajectory_page SOURCES trajectory_page_test.cpp
  DEPENDS nidplan::view nlohmann_json::nlohmann_json)
target_compile_definitions(test_view_trajectory_page PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
add_dependencies(test_view_trajectory_page nidplan)

nidplan_test(test_view_command SOURCES view_command_test.cpp DEPENDS nidplan::view)
target_compile_definitions(test_view_command PRIVATE NIDPLAN_BINARY="$<TARGET_FILE:nidplan>")
add_dependencies(test_view_command nidplan)

nidplan_test(test_view_browser SOURCES browser_test.cpp
  DEPENDS nidplan::view nidplan::sim ZLIB::ZLIB nlohmann_json::nlohmann_json)
target_compile_definitions(test_view_browser PRIVATE
  NIDPLAN_BINARY="$<TARGET_FILE:nidplan>"
  NIDPLAN_CHROMIUM="${NIDPLAN_CHROMIUM}"
  NIDPLAN_SCREENSHOT_DIR="${PROJECT_BINARY_DIR}/screenshots")
add_dependencies(test_view_browser nidplan)

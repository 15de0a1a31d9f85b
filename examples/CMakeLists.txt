# examples
# The plugin template is compiled and tested with the rest, into the tests' plugin folder
# (it is an example, not a shipped plugin).
set(FTB_PLUGIN_TEMPLATE_OUTPUT_DIR ${PROJECT_BINARY_DIR}/tests/test_plugins/template)
add_subdirectory(plugin_template)
